# ctest entries for the bench tests (filled in with them).
