// Shared by the protocol tests: the message of the exception a call throws (a ProtocolError
// unless told otherwise), so each test checks what a refusal says, not only that there was one.
#pragma once

#include <string>

#include "byte_io.h"

namespace busboy::test {

template <typename Error = ProtocolError, typename F>
std::string refusalOf(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(nothing thrown)";
}

}  // namespace busboy::test
