# protocol_client_tests (file names relative to tests/robot_io/).
list(APPEND busboy_robot_io_tests test_dashboard_client.cpp test_primary_client.cpp)
