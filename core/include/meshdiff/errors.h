// SPDX-License-Identifier: MIT
// The error hierarchy. Every type has its key function in core, so its vtable and RTTI live in
// libmeshdiff_core.so and `catch (const meshdiff::IOError&)` works for errors thrown in plugins.
#pragma once

#include <stdexcept>
#include <string>

#include "meshdiff/export.h"

namespace meshdiff {

//! \brief Base of every error meshdiff throws on purpose. `what()` is one line meant for a user.
class MESHDIFF_CORE_API Error : public std::runtime_error
{
public:
    explicit Error(const std::string& message);
    ~Error() override;
};

//! A file could not be read or written, or its bytes do not follow its format.
//! The message names the file and, where there is one, the line or element.
class MESHDIFF_CORE_API IOError : public Error
{
public:
    explicit IOError(const std::string& message);
    ~IOError() override;
};

//! Well-formed input that violates a precondition: NaN coordinates, an index out of range, a face
//! with fewer than three corners, an empty mesh.
class MESHDIFF_CORE_API InvalidInputError : public Error
{
public:
    explicit InvalidInputError(const std::string& message);
    ~InvalidInputError() override;
};

//! A parameter value or parameter declaration is wrong (unknown key, wrong type, out of range).
class MESHDIFF_CORE_API ParamError : public Error
{
public:
    explicit ParamError(const std::string& message);
    ~ParamError() override;
};

//! A plugin library could not be loaded or registered; the message names its path and the reason.
class MESHDIFF_CORE_API PluginLoadError : public Error
{
public:
    explicit PluginLoadError(const std::string& message);
    ~PluginLoadError() override;
};

//! The user asked a long computation to stop (Progress::report returned false).
class MESHDIFF_CORE_API Cancelled : public Error
{
public:
    explicit Cancelled(const std::string& message = "cancelled");
    ~Cancelled() override;
};

}  // namespace meshdiff
