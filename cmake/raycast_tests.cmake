# ctest entries for the raycast tests (filled in with them).
