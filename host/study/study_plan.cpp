#include "study/study_plan.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <random>
#include <set>

#include "study/study_design.hpp"

namespace hri::study {

std::string randomToken() {
  std::ifstream urandom("/dev/urandom", std::ios::binary);
  unsigned char bytes[16];
  if (!urandom.read(reinterpret_cast<char*>(bytes), sizeof(bytes))) return "";
  std::string hex;
  char buf[3];
  for (unsigned char b : bytes) {
    std::snprintf(buf, sizeof(buf), "%02x", b);
    hex += buf;
  }
  return hex;
}

std::vector<Participant> makePlan(int participants, unsigned seed) {
  std::mt19937_64 rng(seed);
  // No 0/O, 1/I/L: codes are read aloud and typed.
  constexpr char kAlphabet[] = "23456789ABCDEFGHJKMNPQRSTUVWXYZ";
  std::uniform_int_distribution<int> letter(0, static_cast<int>(sizeof(kAlphabet)) - 2);
  const auto square = balancedLatinSquare();
  std::vector<Participant> out;
  std::set<std::string> used;
  std::array<int, 4> rows = {0, 1, 2, 3};
  for (int i = 0; i < participants; ++i) {
    if (i % 4 == 0) std::shuffle(rows.begin(), rows.end(), rng);
    Participant p;
    do {
      p.code = "P-";
      for (int k = 0; k < 5; ++k) p.code += kAlphabet[letter(rng)];
    } while (!used.insert(p.code).second);
    p.token = randomToken();
    p.latin_row = rows[i % 4];
    for (int slot = 0; slot < 4; ++slot)
      p.order[slot] = kConditions[square[p.latin_row][slot]].code;
    out.push_back(p);
  }
  return out;
}

}  // namespace hri::study
