#include "tfadTransferOutput.h"

#include "tfadHttpSource.h"

namespace tfad::cli
{
void
PrintTransfer(std::ostream & out, const SidecarReader & reader)
{
  if (const auto * http = dynamic_cast<const HttpSource *>(&reader.Source()))
  {
    const TransferCounts counts = http->Counts();
    out << "  fetched   " << counts.bytesFetched << " of " << reader.FileBytes() << " bytes in " << counts.ranges
        << " ranges, " << counts.requests << " requests (" << counts.bodyBytes << " bytes of responses"
        << (counts.retries > 0 ? ", " + std::to_string(counts.retries) + " retried" : std::string())
        << (http->MultiRange() ? "" : "; the server takes one range per request") << ")\n";
  }
}

nlohmann::ordered_json
TransferJson(const SidecarReader & reader)
{
  const auto * http = dynamic_cast<const HttpSource *>(&reader.Source());
  if (!http)
  {
    return nullptr;
  }
  const TransferCounts counts = http->Counts();
  return { { "bytesFetched", counts.bytesFetched }, { "responseBytes", counts.bodyBytes }, { "ranges", counts.ranges },
           { "requests", counts.requests },         { "retries", counts.retries },        { "multiRange", http->MultiRange() } };
}

} // namespace tfad::cli
