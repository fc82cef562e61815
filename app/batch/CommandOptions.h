#pragma once
// Reading the values of keelson-batch's options: a value that is missing or not of the
// kind asked for is a UsageError naming the option (exit status 1), never an exception
// that ends the process.

#include <cstddef>
#include <string>
#include <vector>

namespace keelson::batch {

// The value after option args[i] (i moves on to it).
std::string takeValue(const std::vector<std::string>& args, std::size_t& i);

// `text` as a finite number; `option` names it in the message.
double parseNumber(const std::string& option, const std::string& text);

// `text` as a whole number of at least 1.
int parseCount(const std::string& option, const std::string& text);

}  // namespace keelson::batch
