#pragma once
// Shared contract of the parser fuzz harnesses (tests/fuzz/README.md): an InputError is the
// expected answer to bad input; any other exception escaping the parser is a bug and aborts
// (so libFuzzer and the replay ctests report it). Also splits "#@set key=value" lines off an
// input as --set overrides, so the override code is fuzzed with the YAML it applies to.
#include <cxxabi.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>
#include <vector>

#include "model/errors.hpp"

#ifdef GTS_FUZZ_TOLERATE_YAML_EXCEPTIONS
#include <yaml-cpp/exceptions.h>

#include <mutex>
#include <set>
#endif

namespace gts_fuzz {

// Folder against which relative file names inside fuzzed problems resolve (read only).
inline const char* const kBaseDir = "/tmp";

inline std::string to_text(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Every line starting with "#@set " (a YAML comment, so the text stays one document) gives
// one override: the rest of the line, e.g. "#@set controller.rho=5".
inline std::vector<std::string> set_lines(const std::string& text) {
  static const std::string tag = "#@set ";
  std::vector<std::string> out;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    if (text.compare(pos, tag.size(), tag) == 0)
      out.push_back(text.substr(pos + tag.size(), end - pos - tag.size()));
    pos = end + 1;
  }
  return out;
}

// Readable name of an exception's dynamic type ("YAML::TypedBadConversion<...>").
inline std::string type_name(const std::type_info& t) {
  int status = 0;
  char* s = abi::__cxa_demangle(t.name(), nullptr, nullptr, &status);
  std::string out = status == 0 && s ? s : t.name();
  std::free(s);
  return out;
}

[[noreturn]] inline void fail(const std::string& kind, const char* what) {
  std::fprintf(stderr, "gts fuzz: BUG: %s escaped the parser: %s\n", kind.c_str(), what);
  std::fflush(stderr);
  std::abort();
}

// Runs `parse`; returns 0 for success or InputError, aborts for anything else.
template <class F>
int guarded(F&& parse) {
  try {
    parse();
  } catch (const gts::InputError&) {
    return 0;
#ifdef GTS_FUZZ_TOLERATE_YAML_EXCEPTIONS
  } catch (const YAML::Exception& e) {
    // Known finding (non-scalar map keys, issue 11): reported once per exception type and
    // message (without its line and column), not a crash.
    static std::mutex m;
    static std::set<std::string> seen;
    std::lock_guard<std::mutex> lock(m);
    const std::string kind = type_name(typeid(e));
    if (seen.size() < 100 && seen.insert(kind + ": " + e.msg).second)
      std::fprintf(stderr, "gts fuzz: tolerated %s: %s\n", kind.c_str(), e.what());
    return 0;
#endif
  } catch (const std::exception& e) {
    fail(type_name(typeid(e)), e.what());
  } catch (...) {
    fail("a non-std exception", "(no message)");
  }
  return 0;
}

}  // namespace gts_fuzz
