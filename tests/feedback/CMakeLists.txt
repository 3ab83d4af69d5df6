deroa_add_test_suite(deroa_feedback_tests
  flown_tracks_test.cpp
  flight_history_test.cpp
  live_events_test.cpp
  reports_test.cpp
)
# GDAL for the independent PROJ conversion the tests compare against (test_gdal.hpp).
target_link_libraries(deroa_feedback_tests PRIVATE deroa::feedback GDAL::GDAL)
