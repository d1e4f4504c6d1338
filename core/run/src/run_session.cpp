#include "monocle/run/run_session.hpp"

#include "monocle/base/diagnostics.hpp"
#include "monocle/base/json_lines_writer.hpp"
#include "monocle/output/decision_json.hpp"

#include <spdlog/spdlog.h>

#include <cerrno>
#include <cstring>
#include <fstream>

namespace monocle {

RunSummary run_session(const RunOptions& options) {
  const PreparedHost host = prepare_host(options.setup);

  // Open everything that can fail on user input before creating any agent:
  // the source, the decisions file and the summary file.
  std::unique_ptr<FrameSource> source = open_frame_source(options.source);
  JsonLinesWriter decisions(options.out);
  std::ofstream summary_file;
  if (options.summary.has_value()) {
    summary_file.open(*options.summary);
    if (!summary_file) {
      throw InputError({Diagnostic{*options.summary,
                                   {},
                                   std::string("cannot write the summary file: ") +
                                       std::strerror(errno) + "; check that its folder exists"}});
    }
  }

  SessionOptions session_options = options.session;
  session_options.realtime = options.source.realtime;
  Session session(host, std::move(source), session_options);
  while (const FrameRecord* record = session.step()) {
    try {
      decisions.write(to_json(*record));
    } catch (const OutputError& error) {
      session.end_with_output_failure(error.what());
    }
  }
  RunSummary summary = session.finish();
  summary.output = options.out == "-" ? "stdout" : options.out;

  if (summary_file.is_open()) {
    summary_file << to_json(summary).dump(2) << '\n';
    summary_file.flush();
    if (!summary_file) {
      spdlog::error("cannot write the summary to {}", options.summary->string());
      summary.output_failed = true;
    }
  }
  return summary;
}

}  // namespace monocle
