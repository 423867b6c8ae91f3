# elaston_parallel: the thread pool the sweeps and the window's workers use (the engine owns no threads).
add_library(elaston_parallel STATIC thread_pool.cpp)
target_include_directories(elaston_parallel PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(elaston_parallel PUBLIC elaston_engine Threads::Threads PRIVATE elaston_warnings)
