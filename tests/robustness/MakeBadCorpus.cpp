// make_bad_corpus DIR: writes the bad-input corpus for looking at by hand
// (scripts/make-bad-corpus.sh); the tests generate their own copy.
#include "BadCorpus.h"
#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_bad_corpus DIR\n";
    return 2;
  }
  for (const auto& e : sf::robust::writeBadCorpus(argv[1]))
    std::cout << e.name << "\t" << e.file << "\n";
  return 0;
}
