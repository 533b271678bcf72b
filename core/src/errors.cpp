// SPDX-License-Identifier: MIT
#include "meshdiff/errors.h"

namespace meshdiff {

Error::Error(const std::string& message) : std::runtime_error(message) {}
Error::~Error() = default;
IOError::IOError(const std::string& message) : Error(message) {}
IOError::~IOError() = default;
InvalidInputError::InvalidInputError(const std::string& message) : Error(message) {}
InvalidInputError::~InvalidInputError() = default;
ParamError::ParamError(const std::string& message) : Error(message) {}
ParamError::~ParamError() = default;
PluginLoadError::PluginLoadError(const std::string& message) : Error(message) {}
PluginLoadError::~PluginLoadError() = default;
Cancelled::Cancelled(const std::string& message) : Error(message) {}
Cancelled::~Cancelled() = default;

}  // namespace meshdiff
