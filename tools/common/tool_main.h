#pragma once
// Every tool's main(): runs the body, and turns any exception into one clear
// line on standard error ("<tool>: error: <what>") and exit status 1. Every
// tool has --version ("<tool> <project version>", exit 0).

#include "common/version.h"

#include <CLI/CLI.hpp>

#include <exception>
#include <string>
#include <iostream>

namespace face::tools {

template <typename Body>
int run_tool(const char* tool_name, Body&& body) {
  try {
    return body();
  } catch (const CLI::ParseError&) {
    throw;  // handled by CLI11's own exit() in the caller
  } catch (const std::exception& e) {
    std::cerr << tool_name << ": error: " << e.what() << "\n";
    return 1;
  }
}

// CLI11 usage errors as one line, like every other failure.
inline void one_line_failures(CLI::App& app, const char* tool_name) {
  app.failure_message([tool_name](const CLI::App*, const CLI::Error& e) {
    return std::string(tool_name) + ": error: " + e.what() + " (see --help)\n";
  });
}

// --version: "<tool> 0.1.0" on standard output, exit 0, before any other option is checked.
inline void add_version_flag(CLI::App& app, const char* tool_name) {
  app.set_version_flag("--version", std::string(tool_name) + " " + kVersion, "print the tool's version and exit");
}

// The --model help of the tools that load the model (src/model/model_locator.h has the order).
inline constexpr const char* kModelOptionHelp =
    "candide3.wfm (default: $CCA_CANDIDE_MODEL, ../shared/data, data/ of the source tree, installed data)";

}  // namespace face::tools

// Adds --version, parses the command line with CLI11 (exit 0 for --help and
// --version, non-zero for usage errors), then runs the body under run_tool.
#define CCA_TOOL_MAIN(app, argc, argv, tool_name, body)          \
  do {                                                            \
    ::face::tools::one_line_failures((app), (tool_name));         \
    ::face::tools::add_version_flag((app), (tool_name));          \
    try {                                                         \
      (app).parse((argc), (argv));                                \
    } catch (const CLI::ParseError& e) {                          \
      return (app).exit(e);                                       \
    }                                                             \
    return ::face::tools::run_tool((tool_name), (body));          \
  } while (0)
