#pragma once
// A program's main with nothing escaping it: the command line is built and parsed, and the
// program run, inside `run`; an exception that escapes even so (an option CLI11 refuses to
// build, memory exhausted) is printed with the program's name and exits with status 1, where
// std::terminate would abort without a word.
#include <cstdio>
#include <exception>

namespace tecs::nodes {

template <typename Run>
int guarded_main(const char* program, Run&& run) noexcept {
  try {
    return run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
  } catch (...) {
    std::fprintf(stderr, "%s: an exception that is not a std::exception\n", program);
  }
  return 1;
}

}  // namespace tecs::nodes
