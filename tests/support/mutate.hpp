#pragma once
// Deterministic mutations of a valid input file, for the bad-input fuzz tests: byte deletions,
// insertions of characters that parsers trip on, duplicated and swapped lines, numbers replaced by
// extreme or non-numeric tokens, truncation.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace pcrit::test {

inline std::string mutate(const std::string& seed, std::mt19937& rng) {
  std::string s = seed;
  const std::vector<std::string> tokens = {"=",    "[",   "]",     "\"",   ",",      "#",   "\n",   "-",
                                           "nan",  "inf", "-inf",  "1e400", "-1e400", "0",   "-0",   "1e-400",
                                           "abc",  " ",   "\t",    "\r",   "[x]",    "==",  ",,,,", "\xff\xfe",
                                           "1.2.3", "e5", "0x10",  "+",    "9999999999999999999999"};
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  const int edits = 1 + static_cast<int>(pick(4));
  for (int e = 0; e < edits && !s.empty(); ++e) {
    switch (pick(6)) {
      case 0: {  // delete a range
        const std::size_t a = pick(s.size()), n = 1 + pick(std::min<std::size_t>(40, s.size() - a));
        s.erase(a, n);
        break;
      }
      case 1:  // insert a token
        s.insert(pick(s.size() + 1), tokens[pick(tokens.size())]);
        break;
      case 2: {  // replace a number with a token
        std::vector<std::size_t> starts;
        for (std::size_t i = 0; i < s.size(); ++i)
          if (std::isdigit(static_cast<unsigned char>(s[i])) && (i == 0 || !std::isalnum(static_cast<unsigned char>(s[i - 1]))))
            starts.push_back(i);
        if (starts.empty()) break;
        const std::size_t a = starts[pick(starts.size())];
        std::size_t b = a;
        while (b < s.size() && (std::isalnum(static_cast<unsigned char>(s[b])) || s[b] == '.' || s[b] == '-')) ++b;
        s.replace(a, b - a, tokens[pick(tokens.size())]);
        break;
      }
      case 3: {  // duplicate a line
        const std::size_t a = s.rfind('\n', pick(s.size()));
        const std::size_t from = a == std::string::npos ? 0 : a + 1, to = s.find('\n', from);
        const std::string line = s.substr(from, to == std::string::npos ? std::string::npos : to - from + 1);
        s.insert(from, line);
        break;
      }
      case 4:  // truncate
        s.resize(pick(s.size() + 1));
        break;
      default: {  // a random byte
        s[pick(s.size())] = static_cast<char>(pick(256));
        break;
      }
    }
  }
  return s;
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The fuzz cases of one kind of file: every file of tests/fuzz_corpus/ whose name starts with
// `corpus_prefix`, then `cases` mutations of the shipped file `seed_path` (both relative to the
// source tree) drawn with the generator seeded by `rng_seed`. Empty if the seed file is missing.
inline std::vector<std::string> fuzz_inputs(const std::string& seed_path, const std::string& corpus_prefix, int cases,
                                            unsigned rng_seed) {
  const std::string root = std::string(PCRIT_SOURCE_DIR) + "/";
  const std::string seed = read_file(root + seed_path);
  if (seed.empty()) return {};
  std::vector<std::string> inputs;
  for (const auto& e : std::filesystem::directory_iterator(root + "tests/fuzz_corpus"))
    if (e.path().filename().string().rfind(corpus_prefix, 0) == 0) inputs.push_back(read_file(e.path().string()));
  std::mt19937 rng(rng_seed);
  for (int k = 0; k < cases; ++k) inputs.push_back(mutate(seed, rng));
  return inputs;
}

}  // namespace pcrit::test
