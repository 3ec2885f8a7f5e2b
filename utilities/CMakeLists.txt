# Command-line tools of libdem used by the benchmarks and scripts in utilities/.
add_executable(demSettle bench/demSettle.C)
target_link_libraries(demSettle PRIVATE dem)
target_compile_options(demSettle PRIVATE ${ENTRAIN_CXX_WARNINGS})
# How far apart two states of one bed are, grain by grain (tests of parallel runs and restarts).
add_executable(compareBeds compareBeds.C)
target_link_libraries(compareBeds PRIVATE dem)
target_compile_options(compareBeds PRIVATE ${ENTRAIN_CXX_WARNINGS})
if(ENTRAIN_WITH_MPI)
  # Throughput and parallel efficiency of the slab decomposition (docs/parallel.md).
  add_executable(demParallelBench bench/demParallelBench.C)
  target_link_libraries(demParallelBench PRIVATE dem)
  target_compile_options(demParallelBench PRIVATE ${ENTRAIN_CXX_WARNINGS})
endif()
