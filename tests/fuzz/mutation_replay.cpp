// A fuzz target's second driver, for the ordinary (GCC, AddressSanitizer) builds that CI makes:
// each input of the target's seed corpus, then mutations of them (bit flips, interesting bytes,
// numbers made huge or negative, cut, repeated and spliced ranges) for a bounded time, from a fixed
// seed so that a run can be repeated. No coverage guidance: that is bench/fuzz/run's libFuzzer
// build. Its job is to make a crash on the corpus' neighbourhood fail the test suite, at no build
// cost beyond the target's own file.
//
//   fuzz_<target>_replay SECONDS SEED CORPUS_DIR...
//
// Before each input it writes the input to fuzz-replay-<pid>.last in the working directory, so
// that a sanitizer abort leaves the input that caused it; an exception escaping the target (any
// but the located fsi::common::Error, which the targets swallow) is reported with that file.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

using Bytes = std::vector<std::uint8_t>;

std::vector<Bytes> read_corpus(int argc, char** argv) {
  std::vector<Bytes> corpus;
  for (int i = 3; i < argc; ++i) {
    for (const auto& entry : std::filesystem::directory_iterator(argv[i])) {
      std::ifstream in(entry.path(), std::ios::binary);
      corpus.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
  }
  return corpus;
}

class Mutator {
 public:
  Mutator(std::uint64_t seed, const std::vector<Bytes>& corpus) : random_(seed), corpus_(corpus) {}

  Bytes next() {
    Bytes input = corpus_[pick(corpus_.size())];
    const std::size_t rounds = 1 + pick(4);
    for (std::size_t r = 0; r < rounds; ++r) mutate(input);
    return input;
  }

 private:
  std::size_t pick(std::size_t n) { return n == 0 ? 0 : random_() % n; }

  void mutate(Bytes& b) {
    static const std::uint8_t interesting[] = {0,   0xff, '\n', '\r', ' ', '-', '9', ':', '[',
                                               ']', '{',  '}',  ',',  '*', '&', '$', '#', '"'};
    static const char* const numbers[] = {
        "-1",     "0",   "4294967297", "99999999999999999999", "1e308",
        "-1e308", "nan", "inf",        "18446744073709551615"};
    switch (b.empty() ? 5 : pick(7)) {
      case 0: b[pick(b.size())] ^= static_cast<std::uint8_t>(1u << pick(8)); break;
      case 1: b[pick(b.size())] = interesting[pick(sizeof interesting)]; break;
      case 2: {  // replace a run of digits by an extreme number
        std::size_t at = pick(b.size());
        while (at < b.size() && !std::isdigit(b[at])) ++at;
        std::size_t end = at;
        while (end < b.size() && (std::isdigit(b[end]) || b[end] == '.')) ++end;
        const std::string n = numbers[pick(std::size(numbers))];
        b.erase(b.begin() + static_cast<std::ptrdiff_t>(at),
                b.begin() + static_cast<std::ptrdiff_t>(end));
        b.insert(b.begin() + static_cast<std::ptrdiff_t>(at), n.begin(), n.end());
        break;
      }
      case 3: {  // cut a range
        const std::size_t at = pick(b.size()),
                          n = 1 + pick(std::min<std::size_t>(64, b.size() - at));
        b.erase(b.begin() + static_cast<std::ptrdiff_t>(at),
                b.begin() + static_cast<std::ptrdiff_t>(at + n));
        break;
      }
      case 4: {  // repeat a range
        const std::size_t at = pick(b.size()),
                          n = 1 + pick(std::min<std::size_t>(64, b.size() - at));
        const Bytes piece(b.begin() + static_cast<std::ptrdiff_t>(at),
                          b.begin() + static_cast<std::ptrdiff_t>(at + n));
        b.insert(b.begin() + static_cast<std::ptrdiff_t>(pick(b.size())), piece.begin(),
                 piece.end());
        break;
      }
      case 5: {  // splice in a range of another corpus input
        const Bytes& other = corpus_[pick(corpus_.size())];
        if (other.empty())
          break;
        const std::size_t at = pick(other.size()),
                          n = 1 + pick(std::min<std::size_t>(256, other.size() - at));
        b.insert(b.begin() + static_cast<std::ptrdiff_t>(pick(b.size() + 1)),
                 other.begin() + static_cast<std::ptrdiff_t>(at),
                 other.begin() + static_cast<std::ptrdiff_t>(at + n));
        break;
      }
      default: b.resize(pick(b.size() + 1)); break;  // truncate
    }
  }

  std::mt19937_64 random_;
  const std::vector<Bytes>& corpus_;
};

void run_one(const Bytes& input, const std::string& last_path) {
  {
    std::ofstream last(last_path, std::ios::binary | std::ios::trunc);
    last.write(reinterpret_cast<const char*>(input.data()),
               static_cast<std::streamsize>(input.size()));
  }
  LLVMFuzzerTestOneInput(input.data(), input.size());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s SECONDS SEED CORPUS_DIR...\n", argv[0]);
    return 2;
  }
  const double seconds = std::atof(argv[1]);
  const std::uint64_t seed = std::strtoull(argv[2], nullptr, 10);
  const std::vector<Bytes> corpus = read_corpus(argc, argv);
  if (corpus.empty()) {
    std::fprintf(stderr, "%s: no corpus inputs in the directories given\n", argv[0]);
    return 2;
  }
  const std::string last_path = "fuzz-replay-" + std::to_string(getpid()) + ".last";
  std::size_t inputs = 0;
  try {
    for (const Bytes& input : corpus) {
      run_one(input, last_path);
      ++inputs;
    }
    Mutator mutator(seed, corpus);
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      run_one(mutator.next(), last_path);
      ++inputs;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: input %zu (seed %llu) let an exception escape: %s; the input is %s\n",
                 argv[0], inputs, static_cast<unsigned long long>(seed), e.what(),
                 last_path.c_str());
    return 1;
  }
  std::filesystem::remove(last_path);
  std::printf(
      "%s: %zu inputs (%zu from the corpus, the rest mutated from seed %llu) in %.0f s, "
      "no crash\n",
      argv[0], inputs, corpus.size(), static_cast<unsigned long long>(seed), seconds);
  return 0;
}
