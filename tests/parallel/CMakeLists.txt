# tests/parallel/: the MPI decomposition under mpirun, ctest label `mpi` (WINGBEAT_MPI only).
# Each run is wingbeat_mpi on a small periodic Taylor-Green box: --verify gathers the slabs and
# exits 1 unless every population is bit-identical to the single-process lattice after the same
# steps (1 rank; 2 ranks on 9 planes: 5 + 4; 3 ranks on 8 planes: 3 + 2 + 3; 3 ranks on 4
# planes: 1 + 2 + 1, slabs without interior rows, BGK in double); too many ranks are refused.
# Open MPI: --oversubscribe (more ranks than cores) and --bind-to none (threads of one rank
# not pinned to one core); as root it also needs OMPI_ALLOW_RUN_AS_ROOT(_CONFIRM). Shared-memory
# transfers use copy-in/copy-out (vader single_copy_mechanism none): containers often forbid the
# cross-process memory access (CMA, ptrace scope) that the default needs.
if(NOT MPIEXEC_EXECUTABLE)
  message(STATUS "wingbeat: no mpiexec/mpirun found (Debian: openmpi-bin); the mpi tests are left out")
  return()
endif()
execute_process(COMMAND ${MPIEXEC_EXECUTABLE} --version OUTPUT_VARIABLE _wb_mpi_version ERROR_QUIET)
set(_wb_mpi_flags "")
if(_wb_mpi_version MATCHES "Open MPI|OpenRTE")
  set(_wb_mpi_flags --oversubscribe --bind-to none)
endif()

function(wingbeat_mpi_test name np)
  add_test(NAME ${name}
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} ${_wb_mpi_flags} ${MPIEXEC_PREFLAGS}
                   $<TARGET_FILE:wingbeat_mpi> ${MPIEXEC_POSTFLAGS} ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS mpi TIMEOUT 60
                       ENVIRONMENT "OMP_NUM_THREADS=1;OMP_PROC_BIND=false;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl_vader_single_copy_mechanism=none")
endfunction()

set(_tg taylor-green --nx 20 --ny 12 --steps 6 --verify)
wingbeat_mpi_test(mpi.TaylorGreenOneRankBitIdentical 1 ${_tg} --nz 9)
wingbeat_mpi_test(mpi.TaylorGreenTwoRanksBitIdentical 2 ${_tg} --nz 9)
wingbeat_mpi_test(mpi.TaylorGreenThreeRanksUnevenBitIdentical 3 ${_tg} --nz 8)
wingbeat_mpi_test(mpi.TaylorGreenThinSlabsBitIdentical 3 ${_tg} --nz 4 --precision double --collision bgk)
wingbeat_mpi_test(mpi.TooManyRanksRefused 3 taylor-green --nx 8 --ny 8 --nz 2)
# Nested grids in slabs with overlaps (src/parallel/mpi/SlabHierarchyFlow.hpp): every owned
# population of every level bit-identical to the whole hierarchy on one process, the
# interfaces crossing the cuts (src/parallel/mpi/MpiNestedCheck.hpp); z slabs: 3 levels on 2
# ranks (12 + 12 level-0 planes), 3 levels on 3 ranks (10 + 4 + 10: the middle slab as thin as
# the level-0 overlap allows), 2 levels on 3 ranks in double; y slabs (the box turned): 3
# levels on 3 ranks (10 + 4 + 10), 2 levels on 3 ranks in double.
wingbeat_mpi_test(mpi.NestedTwoRanksBitIdentical 2 nested --levels 3 --steps 3)
wingbeat_mpi_test(mpi.NestedThreeRanksThinSlabBitIdentical 3 nested --levels 3 --steps 3)
wingbeat_mpi_test(mpi.NestedThreeRanksTwoLevelsDoubleBitIdentical 3 nested --levels 2 --steps 3 --precision double)
wingbeat_mpi_test(mpi.NestedYSlabsThreeRanksBitIdentical 3 nested --levels 3 --steps 3 --axis y)
wingbeat_mpi_test(mpi.NestedYSlabsTwoLevelsDoubleBitIdentical 3 nested --levels 2 --steps 3 --axis y --precision double)
set_tests_properties(mpi.TooManyRanksRefused PROPERTIES PASS_REGULAR_EXPRESSION "error: 3 ranks for a block of 2 planes.*at most 2 ranks")

# `mpirun -np N wingbeat run` (src/parallel/mpi/SlabBodyFlow.hpp, src/run/RankedRun.hpp): the
# tiny passive case of tiny_flapping.toml on 2 ranks (the slab cut through the wing) and on 3
# (an uneven split of the box's planes), against one process; the 2-rank run is also continued
# from its per-rank checkpoints; both write flow snapshots in one piece per rank (stride 1 on 2
# ranks; stride 2 on 3 ranks, the slabs cut on whole output cells: 4 + 2 + 4 planes), compared
# with the single-process snapshots (compare_ranks.py states the criteria). The two-level
# variant tiny_nested.toml (cut along y, lbm.cut_axis = "auto": its finest level is longer
# along y) on 2 ranks (and continued from its checkpoints), on 4 ranks (more than z cuts would
# allow), and along z on 3 ranks (9 + 4 + 9 level-0 planes): the wing and the finer level cross
# the cuts; snapshots one piece per rank and level, blanking included, at stride 1 (on 4 ranks at
# stride 2: the cuts on even level-0 planes, so no output cell of either level is split).
# nested_three_levels.toml (3 levels) on 3 ranks in y slabs (21 + 6 + 21 planes): the wing
# stays on the middle rank, the others find no links but take part in every exchange. On 7
# ranks tiny_nested's y cuts, which must lie inside the finest level (level-0 planes 8 .. 26)
# 4 planes apart (the level-0 overlap), do not fit: refused with exit 2 before anything is
# written.
function(wingbeat_mpi_run_test name np case)
  add_test(NAME ${name}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/compare_ranks.py $<TARGET_FILE:wingbeat>
                   ${MPIEXEC_EXECUTABLE} "${_wb_mpi_flags_text}" ${np}
                   ${CMAKE_CURRENT_SOURCE_DIR}/${case} ${CMAKE_CURRENT_BINARY_DIR}/${name} ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS mpi TIMEOUT 300
                       ENVIRONMENT "OMP_NUM_THREADS=1;OMP_PROC_BIND=false;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl_vader_single_copy_mechanism=none")
endfunction()
string(REPLACE ";" " " _wb_mpi_flags_text "${_wb_mpi_flags}")
wingbeat_mpi_run_test(mpi.FlappingTwoRanksMatchOneProcessAndRestart 2 tiny_flapping.toml --restart --vtk-stride 1)
wingbeat_mpi_run_test(mpi.FlappingThreeRanksUnevenMatchOneProcess 3 tiny_flapping.toml --vtk-stride 2)
wingbeat_mpi_run_test(mpi.FlappingNestedTwoRanksMatchOneProcessAndRestart 2 tiny_nested.toml --restart --vtk-stride 1)
wingbeat_mpi_run_test(mpi.FlappingNestedFourRanksYSlabsMatchOneProcess 4 tiny_nested.toml --vtk-stride 2 --cut-axis y)
wingbeat_mpi_run_test(mpi.FlappingNestedThreeRanksZSlabsMatchOneProcess 3 tiny_nested.toml --vtk-stride 1 --cut-axis z)
wingbeat_mpi_run_test(mpi.FlappingNestedWingOnOneRankOfThree 3 nested_three_levels.toml --vtk-stride 1)

# `wingbeat bench --scaling --ranks 1,2` (src/bench/ScalingBench.hpp): the tiny case on 1 and 2
# ranks through mpirun with the flags above; the CSV's ranks rows carry the halo bytes and the
# exchange time (check_bench_ranks.py states the criteria).
add_test(NAME mpi.BenchScalingRanksByThreads
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_ranks.py $<TARGET_FILE:wingbeat>
                 "${MPIEXEC_EXECUTABLE} ${_wb_mpi_flags_text}" ${CMAKE_CURRENT_SOURCE_DIR}/tiny_flapping.toml
                 ${CMAKE_CURRENT_BINARY_DIR}/bench_ranks)
set_tests_properties(mpi.BenchScalingRanksByThreads PROPERTIES LABELS mpi TIMEOUT 300
                     ENVIRONMENT "OMP_PROC_BIND=false;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl_vader_single_copy_mechanism=none")

add_test(NAME mpi.NestedTooManyRanksRefused
         COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 7 ${_wb_mpi_flags} $<TARGET_FILE:wingbeat> --threads 1
                 run ${CMAKE_CURRENT_SOURCE_DIR}/tiny_nested.toml --out ${CMAKE_CURRENT_BINARY_DIR}/nested_refused)
set_tests_properties(mpi.NestedTooManyRanksRefused PROPERTIES LABELS mpi TIMEOUT 60
                     PASS_REGULAR_EXPRESSION "7 ranks: the nested grids cannot be split: cut along y: .*inside the finest level.*at least 4 planes to each rank, so at most 6 ranks"
                     ENVIRONMENT "OMP_NUM_THREADS=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl_vader_single_copy_mechanism=none")
