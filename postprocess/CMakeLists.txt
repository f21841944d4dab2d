add_executable(sedisph-post sedisph_post_main.cpp)
target_link_libraries(sedisph-post PRIVATE CLI11::CLI11)
target_compile_options(sedisph-post PRIVATE ${SEDISPH_WARNINGS})
