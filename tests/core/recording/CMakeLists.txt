# Recordings: written, read, played back, imported from other software's exports.
busboy_add_gtest(core_recording_tests test_recording.cpp test_frame_import.cpp)
