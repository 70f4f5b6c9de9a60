// The translation unit that builds the tests' precompiled header (tests/CMakeLists.txt,
// tecs_test_pch); it holds nothing of its own.
