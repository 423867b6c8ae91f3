# The pipeline: experiments, runs, sweeps, exporters and the report. Qt Core (JSON) only: no widgets, so the
# same library drives the headless command line and the GUI.
add_library(elaston_pipeline STATIC experiment.cpp files.cpp sample_run.cpp sweep.cpp analysis.cpp outputs.cpp
                                    report.cpp speed_study.cpp)
target_include_directories(elaston_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(elaston_pipeline PUBLIC elaston_engine elaston_stats elaston_statefile elaston_pipeline_spec
                                              Qt6::Core Threads::Threads PRIVATE elaston_parallel elaston_warnings)
target_compile_definitions(elaston_pipeline PRIVATE ELASTON_VERSION="${PROJECT_VERSION}")
