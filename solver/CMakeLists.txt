# The solver library: physics and numerics only. No VTK, TOML or CLI here.
add_library(sedisph_solver STATIC builder.cpp particles.cpp registry.cpp simulation.cpp)
target_include_directories(sedisph_solver PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sedisph_solver PUBLIC TBB::tbb)
target_compile_options(sedisph_solver PRIVATE ${SEDISPH_WARNINGS})
