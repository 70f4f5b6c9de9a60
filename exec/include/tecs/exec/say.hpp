#pragma once
// A command's result, on stdout whatever the log level: what it did, what it wrote and where,
// how long it took, the verdict. Logs (stderr, at --log-level) say how it went; this says what
// came of it, so `tecs run ... > result.txt` keeps it and a quiet log never hides it. Each line
// is flushed at once (a wait that follows it is announced before it starts) and also goes to
// the log at debug level.

#include <iostream>
#include <string_view>

#include "tecs/exec/log.hpp"

namespace tecs::exec {

inline void say(std::string_view line) {
  std::cout << line << std::endl;  // flushed: the next line may be a long wait
  log::debug("{}", line);
}

template <class... Args>
void say(fmt::format_string<Args...> f, Args&&... a) {
  say(std::string_view(fmt::format(f, std::forward<Args>(a)...)));
}

}  // namespace tecs::exec
