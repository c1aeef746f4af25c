#pragma once
// Property every accepted study must have (fuzz/study_parser_fuzzer.cpp,
// fuzz/set_override_fuzzer.cpp): validate_study() accepts it again. Otherwise the
// target aborts with the refusal: a finding.
#include <cstdio>
#include <cstdlib>

#include "study/study.hpp"
#include "util/study_error.hpp"

namespace smctune::fuzz {

inline void expect_valid(const Study& study, const char* what) {
  try {
    validate_study(study);
  } catch (const StudyError& e) {
    std::fprintf(stderr, "smctune fuzz: property broken: %s is refused by validate_study: %s\n", what, e.what());
    std::abort();
  }
}

}  // namespace smctune::fuzz
