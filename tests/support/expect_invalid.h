// A test helper: the call throws std::invalid_argument whose message names every word.
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace shipmotion::testing {

inline void expectThrowsMentioning(const std::function<void()>& call,
                                   const std::vector<std::string>& words) {
  try {
    call();
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    for (const std::string& word : words) {
      EXPECT_NE(message.find(word), std::string::npos) << "'" << word << "' not in: " << message;
    }
  }
}

}  // namespace shipmotion::testing
