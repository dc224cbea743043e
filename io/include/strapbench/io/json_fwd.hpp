// io::Json declared, not defined (nlohmann's json_fwd.hpp): for headers that only name it in a function's
// signature, so that their includers do not compile nlohmann_json's templates. The writers include json.hpp.
#pragma once

#include <nlohmann/json_fwd.hpp>

namespace strapbench::io {

using Json = nlohmann::ordered_json;

}  // namespace strapbench::io
