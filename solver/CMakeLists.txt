# The solver library: physics and numerics only. No VTK, TOML or CLI here.
# The rates loops are instantiated in four files (registry_impl.hpp), built in parallel.
add_library(sedisph_solver STATIC builder.cpp particles.cpp registry.cpp registry_cubic_dynamic.cpp
            registry_cubic_repulsive.cpp registry_wendland_dynamic.cpp
            registry_wendland_repulsive.cpp simulation.cpp)
target_include_directories(sedisph_solver PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sedisph_solver PUBLIC TBB::tbb)
target_compile_options(sedisph_solver PRIVATE ${SEDISPH_WARNINGS})
