// A model file's bytes (safetensors, docs/model.md): a model, or ModelFileError; never a crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "gazecast/model/model_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    gazecast::model::ParseModel(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
  } catch (const gazecast::model::ModelFileError&) {
  }
  return 0;
}
