add_test(NAME hazy COMMAND synvis_tests --test-suite=hazy --no-intro)
