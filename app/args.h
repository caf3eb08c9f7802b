#ifndef STITCHSIM_APP_ARGS_H_
#define STITCHSIM_APP_ARGS_H_

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <ctime>
#include <map>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "app/commands.h"

namespace stitchsim::app {

inline bool WantsHelp(const Args& a) {
  for (const std::string& s : a)
    if (s == "--help" || s == "-h") return true;
  return false;
}

// A command line split into at most one positional argument (a scene) and options: those in
// `valued` take the next argument as value (and may repeat), those in `flags` take none.
struct ParsedArgs {
  std::string positional;
  std::multimap<std::string, std::string> values;
  std::set<std::string> flags;
  std::vector<std::string> All(const std::string& option) const {
    std::vector<std::string> out;
    for (auto [it, end] = values.equal_range(option); it != end; ++it) out.push_back(it->second);
    return out;
  }
  std::string Last(const std::string& option) const {
    const std::vector<std::string> all = All(option);
    return all.empty() ? std::string() : all.back();
  }
};

// Parsed by CLI11; the help texts are our own (WantsHelp, each command's kHelp), so CLI11's help
// flag is off. An option's value is always the next argument, also when it begins with '-' (a
// negative bound, say), as a user of these commands expects.
inline ParsedArgs Parse(const Args& a, const std::set<std::string>& valued,
                        const std::set<std::string>& flags, bool takes_positional) {
  // CLI11 would read an argument that begins with '-' as an option, not a value: such values
  // are joined to their option with '=' first, which CLI11 reads as the value.
  std::vector<std::string> joined;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (valued.count(a[i]) && i + 1 < a.size() && !a[i + 1].empty() && a[i + 1][0] == '-') {
      joined.push_back(a[i] + "=" + a[i + 1]);
      ++i;
    } else {
      joined.push_back(a[i]);
    }
  }
  CLI::App app;
  app.set_help_flag();
  app.allow_windows_style_options(false);
  std::map<std::string, std::vector<std::string>> values;
  std::map<std::string, bool> given;
  for (const std::string& o : valued)
    app.add_option(o, values[o])
        ->expected(1)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
        ->allow_extra_args(false);
  for (const std::string& o : flags) app.add_flag(o, given[o]);
  std::vector<std::string> positional;
  app.add_option("positional", positional);
  std::vector<std::string> reversed(joined.rbegin(), joined.rend());  // CLI11 parses from back
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    // Said in the commands' own words where they name the option.
    for (std::size_t i = 0; i < joined.size(); ++i) {
      const std::string& x = joined[i];
      const std::string name = x.substr(0, x.find('='));
      if (valued.count(x) && i + 1 == joined.size())
        throw UsageError{"option " + x + " needs a value"};
      if (!x.empty() && x[0] == '-' && !valued.count(name) && !flags.count(x))
        throw UsageError{"unknown option '" + x + "'"};
    }
    throw UsageError{e.what()};
  }
  ParsedArgs p;
  // The order in which each option's values were given (CLI11 keeps it per option).
  for (const auto& [o, vs] : values)
    for (const std::string& v : vs) p.values.emplace(o, v);
  for (const auto& [o, on] : given)
    if (on) p.flags.insert(o);
  for (const std::string& x : positional) {
    if (!x.empty() && x[0] == '-') throw UsageError{"unknown option '" + x + "'"};
    if (!takes_positional) throw UsageError{"unexpected argument '" + x + "'"};
  }
  if (positional.size() > 1) throw UsageError{"more than one scene given"};
  if (takes_positional && positional.empty()) throw UsageError{"no scene file given"};
  if (!positional.empty()) p.positional = positional.front();
  return p;
}

// Where and when an output was made, for the stamp at the top of generated reports.
struct Provenance {
  std::string commit;   // git describe --always --dirty of the source tree, or "unknown"
  std::string machine;  // "host, N cores"
  std::string date;     // "YYYY-MM-DD HH:MM UTC"
};

inline Provenance CurrentProvenance() {
  Provenance p;
  p.commit = "unknown";
#ifdef STITCHSIM_SOURCE_DIR
  const std::string git =
      "git -C '" + std::string(STITCHSIM_SOURCE_DIR) + "' describe --always --dirty 2>/dev/null";
  if (FILE* f = popen(git.c_str(), "r")) {
    char buf[128] = {0};
    if (std::fgets(buf, sizeof buf, f) && buf[0]) {
      p.commit = buf;
      while (!p.commit.empty() && (p.commit.back() == '\n' || p.commit.back() == ' '))
        p.commit.pop_back();
    }
    pclose(f);
  }
#endif
  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  p.machine =
      std::string(host) + ", " + std::to_string(std::thread::hardware_concurrency()) + " cores";
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  p.date = date;
  return p;
}

}  // namespace stitchsim::app

#endif  // STITCHSIM_APP_ARGS_H_
