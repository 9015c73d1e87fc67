# Cost of the flight FMU's fmi2DoStep and of a state snapshot, through the C API.
add_executable(bench_flight bench_flight.cpp)
target_link_libraries(bench_flight PRIVATE flight_model benchmark::benchmark)
