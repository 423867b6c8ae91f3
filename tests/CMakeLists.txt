# Every test is registered with CTest and carries labels: engine, stats, app, gui, render, slow.
if(NOT ELASTON_STATS_ONLY)
  add_subdirectory(engine)
endif()
add_subdirectory(stats)
if(NOT ELASTON_STATS_ONLY)
  add_subdirectory(layering)
endif()
