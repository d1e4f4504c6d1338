#include "monocle/run/run_session.hpp"

#include "monocle/base/json_lines_writer.hpp"
#include "monocle/output/decision_json.hpp"

#include <spdlog/spdlog.h>

#include <fstream>

namespace monocle {

RunSummary run_session(const RunOptions& options) {
  const PreparedHost host = prepare_host(options.setup);

  // Open everything that can fail on user input before creating any agent.
  std::unique_ptr<FrameSource> source = open_frame_source(options.source);
  JsonLinesWriter decisions(options.out);

  SessionOptions session_options = options.session;
  session_options.realtime = options.source.realtime;
  Session session(host, std::move(source), session_options);
  while (const FrameRecord* record = session.step()) decisions.write(to_json(*record));
  RunSummary summary = session.finish();
  summary.output = options.out == "-" ? "stdout" : options.out;

  if (options.summary.has_value()) {
    std::ofstream file(*options.summary);
    if (!file) {
      spdlog::error("cannot write the summary to {}; check that its folder exists",
                    options.summary->string());
    } else {
      file << to_json(summary).dump(2) << '\n';
    }
  }
  return summary;
}

}  // namespace monocle
