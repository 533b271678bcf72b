// Adapter: declares template_kind.template_name (and its writer) and registers them.
#include <meshdiff/plugin.h>

#include "template_name.h"

namespace {

using namespace meshdiff;

class TemplateNameReader final : public Reader
{
public:
    TriangleMesh read(const ReadInput& in, const ParamSet&, Progress& progress) const override
    {
        return template_name::read(in.bytes, in.source, progress);
    }
};

class TemplateNameWriter final : public Writer
{
public:
    std::string write(const TriangleMesh& mesh, const ParamSet&) const override
    {
        return template_name::write(mesh);
    }
};

void register_components(Registrar& r)
{
    r.add<TemplateNameReader>({.id = "reader.template_name",
                               .display_name = "Template Title reader",
                               .description =
                                   "Line-based text: 'v X Y Z' and 'f I J K' (0-based); a "
                                   "template: replace it.",
                               .version = "0.1",
                               .extensions = {".template_name"}});
    r.add<TemplateNameWriter>({.id = "writer.template_name",
                               .display_name = "Template Title writer",
                               .description = "Writes what reader.template_name reads, 17 digits.",
                               .version = "0.1",
                               .extensions = {".template_name"}});
}

}  // namespace

MESHDIFF_PLUGIN(register_components)
