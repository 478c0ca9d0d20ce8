#pragma once
// Expects parse_case to throw CaseError whose message contains fragment (usually the key).
// Any other exception escapes and fails the test: bad input must never crash the reader.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "case_config.hpp"

namespace sphfrac::testing {

inline void expect_case_error(const std::string& text, const std::vector<std::string>& overrides,
                              const std::string& fragment) {
  try {
    parse_case(text, overrides, "test_case");
    ADD_FAILURE() << "no CaseError; expected one mentioning '" << fragment << "'";
  } catch (const CaseError& error) {
    EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos)
        << "message: " << error.what() << "\nexpected it to mention: " << fragment;
  }
}

inline void expect_case_error(const std::string& text, const std::string& fragment) {
  expect_case_error(text, {}, fragment);
}

}  // namespace sphfrac::testing
