# Numbers as text in the C conventions (decimal point, no grouping) whatever the process's locale: the one
# place through which every file writer and reader of the project formats and parses numbers. C++ only.
add_library(elaston_text STATIC numbers.cpp)
add_library(elaston::text ALIAS elaston_text)
target_include_directories(elaston_text PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(elaston_text PUBLIC cxx_std_20)
target_link_libraries(elaston_text PRIVATE elaston_warnings)
set_target_properties(elaston_text PROPERTIES POSITION_INDEPENDENT_CODE ON)
