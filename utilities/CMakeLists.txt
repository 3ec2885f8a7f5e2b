# Command-line tools of libdem used by the benchmarks and scripts in utilities/.
add_executable(demSettle bench/demSettle.C)
target_link_libraries(demSettle PRIVATE dem)
target_compile_options(demSettle PRIVATE ${ENTRAIN_CXX_WARNINGS})
