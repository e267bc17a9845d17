// Fuzz target: the flags of `renderlab` and `renderlab render` (app/cli/options.cpp,
// parse_options). The input is split into arguments at newlines (argv has no other
// structure). Options parse or give a one-line error; options that parse (for the CLI) are
// written back as a command line (command_line, the app's "copy command line") that parses
// again to the same settings.
#include "cli/options.h"
#include "cli/render_json.h"

#include <cctype>
#include <cstdint>
#include <cstring>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

std::vector<std::string> split_lines(const uint8_t* data, size_t size) {
  std::vector<std::string> args;
  std::string cur;
  for (size_t i = 0; i < size; ++i) {
    if (data[i] == '\n') {
      args.push_back(cur);
      cur.clear();
    } else {
      cur += char(data[i]);
    }
  }
  if (size > 0) args.push_back(cur);
  return args;
}

// A POSIX shell's words for what command_line writes: blanks separate, '...' quotes, and
// '\'' inside a quoted word is an escaped quote. An unquoted character a shell treats
// specially (; & | * ? $ ( ) < > ` ~ # ! and the like) is a finding: ok is set false.
std::vector<std::string> shell_words(const std::string& line, bool& ok) {
  std::vector<std::string> words;
  std::string cur;
  bool in_word = false, quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    char c = line[i];
    if (quoted) {
      if (c == '\'') quoted = false;
      else cur += c;
    } else if (c == '\'') {
      quoted = in_word = true;
    } else if (c == '\\' && i + 1 < line.size()) {
      cur += line[++i];  // quoted() writes \' between quoted parts
      in_word = true;
    } else if (c == ' ') {
      if (in_word) words.push_back(cur);
      cur.clear();
      in_word = false;
    } else {
      if (!(std::isalnum(static_cast<unsigned char>(c)) || (c != 0 && std::strchr("_./,:=+@%-", c)))) ok = false;
      cur += c;
      in_word = true;
    }
  }
  if (quoted) ok = false;
  if (in_word) words.push_back(cur);
  return words;
}

// A broken property: say which, for the artifact's reader, then abort (libFuzzer's crash).
[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz_cli: %s\n", what.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::vector<std::string> args = split_lines(data, size);
  (void)rlab::cli::parse_options(args, /*window=*/true);
  rlab::Expected<rlab::cli::RenderOptions> options = rlab::cli::parse_options(args, /*window=*/false);
  if (!options) {
    if (options.error().find('\n') != std::string::npos) fail("a multi-line error: " + options.error());
    return 0;
  }
  const std::string line = rlab::cli::command_line(options->scene, options->settings, options->camera_file);
  bool shell_safe = true;
  std::vector<std::string> words = shell_words(line, shell_safe);
  if (!shell_safe) fail("command_line wrote a word a shell would change: " + line);
  if (words.size() < 2 || words[1] != "render") fail("command_line wrote " + line);
  words.erase(words.begin(), words.begin() + 2);  // build/bin/renderlab render
  rlab::Expected<rlab::cli::RenderOptions> again = rlab::cli::parse_options(words, false);
  if (!again) fail(line + " does not parse: " + again.error());  // a command line the app offers must run
  rlab::RenderSettings a = options->settings, b = again->settings;
  a.threads = b.threads = 0;  // not part of the command line
  // The seed only steers the jittered pattern; command_line writes it for that pattern alone.
  if (a.aa != rlab::AntiAliasing::jittered) a.aa_seed = b.aa_seed;
  if (rlab::cli::settings_json(a) != rlab::cli::settings_json(b) || again->scene != options->scene ||
      again->camera_file != options->camera_file)
    fail(line + " parses to other settings: " + rlab::cli::settings_json(a).dump() + " vs " +
         rlab::cli::settings_json(b).dump());
  return 0;
}
