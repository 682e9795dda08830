#include "stepgraph/views/AtomicOutput.h"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace stepgraph::views {

namespace fs = std::filesystem;

AtomicOutput::AtomicOutput(fs::path destination) : destination_(std::move(destination)) {
  static std::atomic<unsigned> counter{0};
  const fs::path folder = destination_.parent_path();
  if (!folder.empty()) {
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec) {
      throw std::runtime_error(folder.string() + ": cannot create the output folder (" +
                               ec.message() + ")");
    }
  }
  const std::string name = "." + destination_.stem().string() + ".tmp" +
                           std::to_string(::getpid()) + "-" + std::to_string(counter++) +
                           destination_.extension().string();
  temporary_ = folder / name;
}

AtomicOutput::~AtomicOutput() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(temporary_, ec);
  }
}

void AtomicOutput::commit() {
  std::error_code ec;
  const auto size = fs::file_size(temporary_, ec);
  if (ec || size == 0) {
    throw std::runtime_error(destination_.string() + ": the exporter wrote nothing");
  }
  fs::rename(temporary_, destination_, ec);
  if (ec) {
    throw std::runtime_error(destination_.string() + ": cannot replace the file (" + ec.message() +
                             ")");
  }
  committed_ = true;
}

void writeBytesAtomic(const fs::path& path, std::string_view bytes) {
  AtomicOutput out(path);
  {
    std::ofstream file(out.temporary(), std::ios::binary | std::ios::trunc);
    if (!file) throw std::runtime_error(path.string() + ": cannot open for writing");
    file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    file.flush();
    if (!file) throw std::runtime_error(path.string() + ": write failed (disk full?)");
  }
  out.commit();
}

}  // namespace stepgraph::views
