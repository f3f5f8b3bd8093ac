#ifndef tfadSidecarLocation_h
#define tfadSidecarLocation_h

#include "tfadByteSource.h"

#include <memory>
#include <string>

namespace tfad
{
/** True for an http:// or https:// URL (the scheme in any case). */
bool IsUrl(const std::string & location);

/** True when a path, or a URL's path (its query and fragment aside), ends in .tfad. */
bool NamesSidecar(const std::string & location);

/** The location as it may be shown: a URL's user information (a user and password, or a token)
 *  replaced by "***"; anything else as it is. */
std::string RedactedLocation(const std::string & location);

/** The bytes of a sidecar at a path or a URL (HttpSource with default options); throws
 *  CodecError (Io) naming the location if it cannot be opened. */
std::unique_ptr<ByteSource> OpenSidecarSource(const std::string & location);

} // namespace tfad

#endif
