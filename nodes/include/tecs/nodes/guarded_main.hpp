#pragma once
// A program's main with nothing escaping it: the command line is built and parsed, and the
// program run, inside `run`; an exception that escapes even so (an option CLI11 refuses to
// build, memory exhausted) is printed with the program's name and exits with status 1, where
// std::terminate would abort without a word. A write past a file-size limit (RLIMIT_FSIZE,
// `ulimit -f`) fails with EFBIG and is handled as a full disk is, instead of SIGXFSZ killing the
// program with a core dump.
#include <csignal>
#include <cstdio>
#include <exception>

namespace tecs::nodes {

template <typename Run>
int guarded_main(const char* program, Run&& run) noexcept {
  std::signal(SIGXFSZ, SIG_IGN);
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
