// The embedding facade (<teamd/mas.h>) over the runtime.
#include <teamd/mas.h>

#include "mas/runtime.h"
#include "syntax/diagnostics.h"
#include "syntax/parse.h"

namespace teamd {
namespace {

RuntimeOptions runtime_options(MasOptions o) {
  RuntimeOptions r;
  r.threads = o.threads;
  r.speed = o.speed;
  r.max_time_s = o.max_time_s;
  r.exit_when_idle = o.exit_when_idle;
  r.library_paths = std::move(o.library_paths);
  if (o.output) r.output = std::move(o.output);
  return r;
}

}  // namespace

Mas::Mas(MasOptions options)
    : library_paths_(options.library_paths),
      runtime_(std::make_unique<Runtime>(runtime_options(std::move(options)))) {}
Mas::~Mas() = default;

ActionRegistry& Mas::internal_actions() { return runtime_->internal_actions(); }
void Mas::register_environment(const std::string& name, EnvironmentFactory factory) {
  runtime_->register_environment(name, std::move(factory));
}
void Mas::set_environment(std::unique_ptr<Environment> environment) {
  runtime_->set_environment(std::move(environment));
}

Expected<bool> Mas::load(const std::string& mas2j_path) {
  auto project = parse_mas2j_file(mas2j_path);
  if (!project.ok()) return Error{format_errors(project.diagnostics)};
  return runtime_->load(*project.value);
}

Expected<bool> Mas::add_agent(const std::string& name, std::string_view source,
                              const std::string& file_name) {
  ParseOptions options;
  options.library_paths = library_paths_;
  auto program = parse_agent_text(source, file_name.empty() ? name + ".asl" : file_name, options);
  if (!program.ok()) return Error{format_errors(program.diagnostics)};
  auto added = runtime_->add_agent(name, *program.value);
  if (!added) return added.error();
  return true;
}

EnvironmentHost& Mas::host() { return *runtime_; }
int Mas::run() { return runtime_->run(); }
void Mas::stop(int exit_code) { runtime_->stop(exit_code); }

}  // namespace teamd
