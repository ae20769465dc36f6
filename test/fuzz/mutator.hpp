#pragma once
// Deterministic mutations of valid inputs, for the fuzz tests: bit flips,
// random bytes, interesting integers written over the small int32 values
// a message's counts and string lengths are made of, interesting doubles,
// cuts, insertions, deletions, repeats.  One seed gives one sequence.

#include <cstdint>
#include <random>
#include <vector>

namespace hallux::test {

class Mutator {
 public:
  explicit Mutator(uint64_t seed) : rng_(seed) {}

  // 1..4 mutations of `valid`.  The first `keep` bytes stay as they are, but
  // for one mutant in twenty (a message's fingerprint and run id, so most
  // mutants reach the decoder of the node under test).
  std::vector<uint8_t> mutate(const std::vector<uint8_t>& valid, size_t keep = 0);
  // A number in [0, n).
  size_t below(size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<size_t>(0, n - 1)(rng_); }
  bool chance(double p) { return std::uniform_real_distribution<double>(0, 1)(rng_) < p; }

 private:
  void one(std::vector<uint8_t>& b, size_t keep);
  std::mt19937_64 rng_;
};

}  // namespace hallux::test
