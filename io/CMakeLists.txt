# strapbench::io — the readers and writers of strapbench's files (IMU increments, navigation epochs), text
# or .npy; one of each, shared by every command. Errors name file, line and field (io/README.md).
add_library(strapbench_io STATIC src/text_table.cpp src/imu_file.cpp src/imu_stream.cpp src/nav_file.cpp src/atomic_file.cpp
                          src/large_buffer.cpp src/number_text.cpp src/npy.cpp src/file_format.cpp
                          src/record_checks.cpp src/write_rows.cpp src/track_files.cpp src/nav_writer_thread.cpp
                          src/gps_time.cpp src/json.cpp)
add_library(strapbench::io ALIAS strapbench_io)
target_include_directories(strapbench_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)  # io::NavWriterThread
target_link_libraries(strapbench_io PUBLIC nlohmann_json::nlohmann_json)  # json.hpp's io::Json (header-only)
target_link_libraries(strapbench_io PUBLIC strapbench::kernels Threads::Threads PRIVATE strapbench_options)

if(STRAPBENCH_BUILD_TESTS)
  add_subdirectory(tests)
endif()
