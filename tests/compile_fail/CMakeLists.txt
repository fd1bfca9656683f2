# tests/compile_fail
