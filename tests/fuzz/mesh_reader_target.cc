#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "core/mesh_file_reader.h"
#include "tests/fuzz/fuzz_targets.h"

namespace ridgeline {

int FuzzMeshReader(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  static const char* const kExtensions[] = {"obj", "off", "ply", "stl"};
  const std::string path = std::string("/tmp/ridgeline-fuzz-") +
                           std::to_string(getpid()) + "." +
                           kExtensions[data[0] % 4];
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1),
              static_cast<std::streamsize>(size - 1));
  }
  ReadMeshFile(path).status().IgnoreError();
  std::remove(path.c_str());
  return 0;
}

}  // namespace ridgeline
