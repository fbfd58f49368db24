#pragma once
/// Command-line options whose values carry units, so that `--ma 70 N*m` works as typed (the
/// shell splits it into "70" and "N*m") as well as `--ma "70 N*m"` and `--ma 70N*m`. Used by
/// the belt, shaft and stress subcommands.
#include <CLI/CLI.hpp>

#include <cctype>
#include <memory>
#include <string>
#include <vector>

#include "core/input_error.hpp"

namespace blue::cli {

/// Joins tokens into quantities: a token that is only a number takes the next token as its
/// unit when that one does not start with a digit, a sign or a dot ("70", "N*m" -> "70 N*m").
inline std::vector<std::string> group_quantities(const std::vector<std::string>& tokens) {
  auto is_number = [](const std::string& t) {
    if (t.empty()) return false;
    std::size_t used = 0;
    try {
      std::stod(t, &used);
    } catch (const std::logic_error&) {
      return false;
    }
    return used == t.size();
  };
  auto starts_numeric = [](const std::string& t) {
    return !t.empty() && (std::isdigit(static_cast<unsigned char>(t[0])) || t[0] == '-' || t[0] == '+' || t[0] == '.');
  };
  std::vector<std::string> out;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    if (is_number(tokens[i]) && i + 1 < tokens.size() && !starts_numeric(tokens[i + 1])) {
      out.push_back(tokens[i] + " " + tokens[i + 1]);
      ++i;
    } else {
      out.push_back(tokens[i]);
    }
  }
  return out;
}

/// Adds `name` taking `count` quantities (each one or two tokens) into `target`.
inline CLI::Option* add_quantities(CLI::App* app, const std::string& name, std::vector<std::string>& target,
                                   std::size_t count, const std::string& description) {
  auto* opt = app->add_option_function<std::vector<std::string>>(
      name,
      [&target, name, count](const std::vector<std::string>& tokens) {
        target = group_quantities(tokens);
        if (target.size() != count) {
          std::string got;
          for (const auto& t : tokens) got += (got.empty() ? "" : " ") + t;
          throw InputError(name + " = " + got + ": expected " + std::to_string(count) +
                           (count == 1 ? " value with its unit" : " values with their units") + ", e.g. " + name +
                           (count == 1 ? " 6 mm" : " 6 mm 7.6 mm"));
        }
      },
      description);
  opt->expected(static_cast<int>(count), static_cast<int>(2 * count));
  return opt;
}

/// One quantity into a string.
inline CLI::Option* add_quantity(CLI::App* app, const std::string& name, std::string& target,
                                 const std::string& description) {
  auto* opt = app->add_option_function<std::vector<std::string>>(
      name,
      [&target, name](const std::vector<std::string>& tokens) {
        const auto q = group_quantities(tokens);
        if (q.size() != 1) {
          std::string got;
          for (const auto& t : tokens) got += (got.empty() ? "" : " ") + t;
          throw InputError(name + " = " + got + ": expected one value with its unit, e.g. " + name + " 6 mm");
        }
        target = q.front();
      },
      description);
  opt->expected(1, 2);
  return opt;
}

}  // namespace blue::cli
