find_package(benchmark REQUIRED)
add_executable(bench_fresnel bench_fresnel.cpp)
target_link_libraries(bench_fresnel PRIVATE glance benchmark::benchmark)
target_compile_options(bench_fresnel PRIVATE ${GLANCE_WARNINGS})
