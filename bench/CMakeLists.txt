# Micro-benchmarks (Google Benchmark). Whole-program benchmarks are run by scripts/bench.
file(GLOB micro_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/micro/*.cpp)
if(micro_sources AND benchmark_FOUND)
  add_executable(teamd_micro_bench ${micro_sources})
  target_link_libraries(teamd_micro_bench PRIVATE teamd_interpreter_internals benchmark::benchmark)
  teamd_warnings(teamd_micro_bench)
  # Each benchmark file opens the namespace of the library it measures (teamd, teamd::nxt):
  # compiled together their names would clash.
  set_target_properties(teamd_micro_bench PROPERTIES UNITY_BUILD OFF)
endif()
if(TARGET teamd_nxt_bridge AND TARGET teamd_micro_bench)
  # benchmark_main supplies main() unless a bench file defines BENCHMARK_MAIN itself.
  target_link_libraries(teamd_micro_bench PRIVATE teamd_nxt_bridge_internals benchmark::benchmark_main)
endif()
if(TARGET teamd_nxt_bridge)
  # Benchmark 9 (reaction latency): a minimal loopback robot that times BUMP -> CMD BEEP.
  add_executable(nxt_latency latency/nxt_latency.cpp)
  target_link_libraries(nxt_latency PRIVATE teamd_nxt_bridge_internals teamd_interpreter_internals)
  teamd_warnings(nxt_latency)
endif()
