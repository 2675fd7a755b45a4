// The translation unit that builds the tests' precompiled header (inbetween_test_pch in
// tests/CMakeLists.txt); the header itself is what the target's precompile list names. It
// defines nothing: an object library needs one source.
