#include "stepgraph/views/AtomicOutput.h"

#include <stdexcept>
#include <system_error>

namespace stepgraph::views {

namespace fs = std::filesystem;

AtomicOutput::AtomicOutput(fs::path destination)
    : destination_(std::move(destination)), file_(destination_) {}

void AtomicOutput::commit() {
  // An exporter that failed silently leaves an empty (or no) file: keep the old one instead.
  std::error_code ec;
  const auto size = fs::file_size(file_.temporaryPath(), ec);
  if (ec || size == 0) {
    throw std::runtime_error(destination_.string() + ": the exporter wrote nothing");
  }
  file_.commit();
}

void writeBytesAtomic(const fs::path& path, std::string_view bytes) {
  io::writeFileAtomic(path, bytes);
}

}  // namespace stepgraph::views
