#ifndef tfadTransferOutput_h
#define tfadTransferOutput_h

#include "tfadSidecarReader.h"

#include <nlohmann/json.hpp>

#include <ostream>

namespace tfad::cli
{
/** For a sidecar read over HTTP, what crossed the network ("  fetched ..."); nothing for a file. */
void PrintTransfer(std::ostream & out, const SidecarReader & reader);
/** The same as JSON (docs/JsonOutput.md, "transfer"): null for a file. */
nlohmann::ordered_json TransferJson(const SidecarReader & reader);

} // namespace tfad::cli

#endif
