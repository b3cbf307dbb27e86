// The skeleton every alta tool shares.
//
// A tool's main() declares its options on tool.app(), then hands a body to
// Tool::run(). The skeleton owns what every tool does the same way: parsing
// (unknown options are errors, negative numbers are values), --help and
// --version, the input file argument ("-" or nothing for stdin), -o FILE
// (written beside FILE and renamed into place only on success), -v and -q,
// turning every exception into one line "alta-x: error: ..." and its exit
// code, and checking that standard output was written and closed without
// error.
//
//   int main(int argc, char** argv) {
//     alta::cli::Tool tool("alta-x", "one-line summary");
//     Options opt;
//     tool.app().add_option("--to", opt.to, "...")->required();
//     return tool.run(argc, argv, [&] { run(tool, opt); });
//   }
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "alta/error.h"
#include "alta/stream/header.h"
#include "alta/stream/reader.h"
#include "alta/stream/sink.h"
#include "alta/stream/writer.h"

namespace alta::cli {

class OutputFile;  // the file behind -o (src/cli/output_file.h)

enum class InputKind {
  kNone,    // the tool reads nothing (generators)
  kStream,  // an alta stream; the file argument is optional, stdin by default
  kFile,    // a file in another format; the file argument is optional too
};

enum class OutputKind {
  kStream,  // an alta stream: refused when stdout is a terminal
  kBinary,  // a foreign binary format (MERL): refused on a terminal too
  kText,    // text
};

class Tool {
 public:
  Tool(std::string name, std::string summary, InputKind input = InputKind::kStream,
       OutputKind output = OutputKind::kStream);
  ~Tool();

  CLI::App& app() { return app_; }
  const std::string& name() const { return name_; }

  // Parses the command line and runs body; returns the exit code for main.
  int run(int argc, char** argv, const std::function<void()>& body);

  // The input argument: a path, or "-" for standard input.
  const std::string& input_path() const { return input_path_; }
  // An alta stream on the input argument, opened on first use.
  stream::StreamReader& input_stream();

  // The output descriptor (stdout, or a temporary beside -o FILE), opened on
  // first use. Refuses a terminal for binary output.
  int output_fd();
  // Changes what the output is, for a tool whose options decide it (text or
  // binary); before the output is first used.
  void set_output_kind(OutputKind kind) { output_kind_ = kind; }
  // An alta stream on the output, opened on first use.
  stream::StreamWriter& output_stream();
  // The output stream behind a sink that adds this tool's command line to
  // the history of every dataset: where a tool's results go.
  stream::SampleSink& output();
  // Wraps any sink (a writer of another format) the same way.
  std::unique_ptr<stream::SampleSink> with_history(stream::SampleSink& next) const;

  // The command line as a shell would re-run it, for a header's history.
  const std::string& command_line() const { return command_line_; }

  // The tool's names for the settings libalta's messages name by their
  // fields (error.h): {"numerator_terms", "--np"}. Errors, warnings and
  // verbose lines are shown with them.
  void set_field_names(FieldNames names) { field_names_ = std::move(names); }
  const FieldNames& field_names() const { return field_names_; }

  int verbosity() const { return verbosity_; }
  bool quiet() const { return quiet_; }
  // "alta-x: message" on stderr, only with -v.
  void verbose(const std::string& message) const;
  // "alta-x: warning: message" on stderr, unless -q.
  void warn(const std::string& message) const;

  // A progress line: "alta-x: text" on stderr, redrawn in place, for long
  // work. Only where it can be redrawn: progress_wanted() says whether
  // stderr is a terminal (not TERM=dumb) and there is no -q; a tool asks it
  // before showing any. The line is cleared before any other message
  // (verbose, warn, an error) and when the tool ends; cut to the
  // terminal's width so that it never wraps.
  bool progress_wanted() const;
  // Whether a redraw is due: ten a second at most, so that a caller need
  // not build the text for every step of its work.
  bool progress_due() const;
  void progress(const std::string& text) const;
  void clear_progress() const;

 private:
  void finish_output();
  void discard_output();

  std::string name_;
  CLI::App app_;
  InputKind input_kind_;
  OutputKind output_kind_;
  std::string input_path_ = "-";
  std::string output_path_;                  // empty: stdout
  std::unique_ptr<OutputFile> output_file_;  // -o FILE, once opened
  int output_fd_ = -1;
  int verbosity_ = 0;
  bool quiet_ = false;
  mutable bool progress_shown_ = false;
  mutable std::chrono::steady_clock::time_point progress_drawn_{};
  std::string command_line_;
  FieldNames field_names_;
  std::unique_ptr<stream::StreamReader> reader_;
  std::unique_ptr<stream::StreamWriter> writer_;
  std::unique_ptr<stream::SampleSink> stamped_output_;
};

// Parses "a,b,c" into numbers, accepting negative values; throws UsageError
// naming the option when an element is not a number or the count is wrong
// (expected 0 means any count).
std::vector<double> parse_number_list(const std::string& option, const std::string& text,
                                      std::size_t expected = 0);

}  // namespace alta::cli
