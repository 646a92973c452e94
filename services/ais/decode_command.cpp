#include "services/ais/decode_command.hpp"

#include <ostream>

#include "common/ais/decoder.hpp"
#include "services/ais/input.hpp"
#include "services/ais/summary.hpp"

namespace vfleet::ais_cli {
namespace {

// Longer than the decoder accepts, so that a cut line is still reported as too long.
constexpr std::size_t kReadLimit = ais::kMaxLineLength + 1;

}  // namespace

int RunDecode(const DecodeOptions& options, std::ostream& out, std::ostream& err) {
  std::string open_error;
  auto input = Input::Open(options.input, open_error);
  if (!input) {
    err << "vfleet-ais decode: cannot read " << open_error << '\n';
    return 2;
  }

  ais::Decoder decoder(options.reassembly);
  GpsdJsonWriter writer(options.json);
  std::size_t printed = 0;
  const auto emit = [&](const ais::FeedResult& result) {
    for (const auto& message : result.messages) {
      if (auto json = writer.Convert(message)) {
        out << DumpLine(*json) << '\n';
        ++printed;
      }
    }
    if (!options.quiet) PrintRejections(result.rejections, err);
  };

  std::string line;
  std::size_t number = 0;
  while (ReadBoundedLine(input->stream(), line, kReadLimit)) {
    emit(decoder.Feed(line, ++number, MonotonicNowNs()));
    if (!out) break;
  }
  if (input->stream().bad()) {
    err << "vfleet-ais decode: " << input->name() << ": read error after line " << number << '\n';
    return 1;
  }
  emit(decoder.Finish());
  out.flush();
  PrintSummary("decode", input->name(), decoder.statistics(), std::to_string(printed) + " printed", err);
  if (!out) {
    err << "vfleet-ais decode: cannot write the output\n";
    return 1;
  }
  return 0;
}

}  // namespace vfleet::ais_cli
