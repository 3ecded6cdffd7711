add_test(NAME planner COMMAND synvis_tests --test-suite=planner --no-intro)
