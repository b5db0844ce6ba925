// make_bad_corpus DIR: writes the bad-input corpus for looking at by hand
// (scripts/make-bad-corpus.sh); the tests generate their own copy.
// make_bad_corpus --dense N FILE: an N-point phantom PLY (memory tests).
#include "BadCorpus.h"
#include <iostream>
#include <string>

int main(int argc, char** argv) {
  if (argc == 4 && std::string(argv[1]) == "--dense") {
    sf::robust::writeHugePhantomPly(argv[3], std::stoull(argv[2]));
    return 0;
  }
  if (argc != 2) {
    std::cerr << "usage: make_bad_corpus DIR | make_bad_corpus --dense N FILE\n";
    return 2;
  }
  for (const auto& e : sf::robust::writeBadCorpus(argv[1]))
    std::cout << e.name << "\t" << e.file << "\n";
  return 0;
}
