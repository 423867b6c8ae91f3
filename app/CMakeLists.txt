# The pipeline and the programs. For now: the thread pool that executes the engine's lanes and the
# engine demo that the README's run command starts.
add_library(elaston_parallel STATIC parallel/thread_pool.cpp)
target_include_directories(elaston_parallel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(elaston_parallel PUBLIC elaston_engine Threads::Threads PRIVATE elaston_warnings)

add_executable(elaston_demo demo/engine_demo.cpp)
target_link_libraries(elaston_demo PRIVATE elaston_engine elaston_parallel elaston_warnings)
