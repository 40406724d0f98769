// Fuzzes the overtake-miqp/1 reader (formulation/instance_io.h) with arbitrary bytes.
// Properties: every reject is an InstanceError (what `overtake solve` reports as an `error`
// line); an accepted instance passes ValidateInstance, and writing it and reading it back
// gives the same instance (the writer is lossless, the reader accepts what the writer writes).
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <string_view>

#include "formulation/instance_io.h"
#include "fuzz/fuzz_check.h"

namespace {

using overtake::formulation::Instance;
using overtake::fuzz::Fail;
using overtake::fuzz::Require;

void CheckAccepted(const Instance& instance) {
  overtake::formulation::ValidateInstance(instance);
  const std::string text = overtake::formulation::SerializeInstance(instance);
  const Instance again = overtake::formulation::ParseInstance(text);
  Require(overtake::formulation::SerializeInstance(again) == text, "instance changed on write and read back");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Instance instance;
  try {
    instance = overtake::formulation::ParseInstance(text);
  } catch (const overtake::formulation::InstanceError&) {
    return 0;  // a clean reject
  } catch (const std::exception& e) {
    Fail(std::string("reject by a foreign exception: ") + e.what());
  }
  try {
    CheckAccepted(instance);
  } catch (const std::exception& e) {
    Fail(std::string("an accepted instance does not survive write and read: ") + e.what());
  }
  return 0;
}
