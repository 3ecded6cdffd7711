# ctest entries for the reduction tests (filled in with them).
