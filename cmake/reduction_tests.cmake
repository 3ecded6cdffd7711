# ctest entries for the reduction tests (tests/test_reductions.cpp): compute, mipmap, cpu with and
# without pixel buffer objects, and per-frame occlusion queries, against truth and against pingpong.
add_test(NAME reductions COMMAND synvis_tests --test-suite=reductions --no-intro)
set_tests_properties(reductions PROPERTIES SKIP_RETURN_CODE 77)
