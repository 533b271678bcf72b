// Adapter: declares @kind@.@name@ (and its writer) and registers them.
#include <meshdiff/plugin.h>

#include "@name@.h"

namespace {

using namespace meshdiff;

class @Name @Reader final
    : public
      Reader{public : TriangleMesh read(const ReadInput& in, const ParamSet&, Progress& progress)
                 const override{return @name @ ::read(in.bytes, in.source, progress);
}  // namespace
}
;

class @Name @Writer final
    : public Writer{public : std::string write(const TriangleMesh& mesh, const ParamSet&)
                        const override{return @name @ ::write(mesh);
}
}
;

void register_components(Registrar& r)
{
    r.add<@Name @Reader>({.id = "reader.@name@",
                          .display_name = "@title@ reader",
                          .description = "Line-based text: 'v X Y Z' and 'f I J K' (0-based); a "
                                         "template: replace it.",
                          .version = "0.1",
                          .extensions = {".@name@"}});
    r.add<@Name @Writer>({.id = "writer.@name@",
                          .display_name = "@title@ writer",
                          .description = "Writes what reader.@name@ reads, 17 digits.",
                          .version = "0.1",
                          .extensions = {".@name@"}});
}

}  // namespace

MESHDIFF_PLUGIN(register_components)
