#include "tfadCommands.h"
#include "tfadTransferOutput.h"
#include "tfadLodOptions.h"
#include "tfadViewOptions.h"
#include "tfadSceneValidation.h"
#include "tfadSidecarLocation.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

namespace tfad::cli
{
namespace
{
struct SelectArguments
{
  std::string input;
  std::string transferFunction;
  ViewOptions view;
  double      step = RenderSettings{}.step;
  LodOptions  lod;
  std::string compositing; // empty: the TF's
  bool        json = false;
  unsigned    threads = 0;
};

void
RunSelect(const SelectArguments & args, const CLI::App & command)
{
  UseThreads(args.threads);
  const SidecarReader reader(OpenSidecarSource(args.input));
  LodSelector         selector(reader);
  LodSettings         lod;
  args.lod.Override(lod, command);
  CameraSpec     view;
  RenderSettings render;
  args.view.Override(view, render.width, render.height, command);
  render.step = args.step;
  ValidateCamera(view);
  ValidateRenderSettings(render);
  ValidateLodSettings(lod);
  const Camera           camera = view.Resolve(reader.Header().geometry);
  const TransferFunction tf = TransferFunction::Load(args.transferFunction);
  const Compositing      compositing = args.compositing.empty() ? tf.IntendedCompositing() : ParseCompositing(args.compositing);
  SelectionRequest request = MakeSelectionRequest(lod, tf, camera.ViewDirection(), args.step, compositing);
  request.frame = ViewFrame{ camera, render.width, render.height }; // as the render of this view reads
  const SelectionOutcome outcome = selector.Select(request);
  if (args.json)
  {
    auto selection = SelectionJson(outcome, lod, reader.Grid().BlockCount());
    selection["transfer"] = TransferJson(reader);
    std::cout << selection.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
  }
  else
  {
    PrintSelection(std::cout, outcome, lod, reader.Grid().BlockCount());
    PrintTransfer(std::cout, reader);
  }
}
} // namespace

void
RegisterSelectCommand(CLI::App & app)
{
  auto   args = std::make_shared<SelectArguments>();
  auto * command = app.add_subcommand("select", "Choose a level per block of a .tfad for a TF and viewpoint; print it");
  command->add_option("input", args->input, ".tfad sidecar")->required();
  command->add_option("--tf", args->transferFunction, "Transfer function: JSON, or presets.xml:NAME")->required();
  args->view.Add(*command); // the view and image as for render: the frame decides what is read
  command->add_option("--step", args->step, "Render step in mm (for occlusion)")->check(PositiveNumber());
  args->lod.Add(*command);
  command->add_option("--compositing", args->compositing,
                      "composite, mip or minip, as the render will (MIP and MinIP take no occlusion; default: mip for a "
                      "Slicer *-MIP preset, else composite)")
    ->check(CLI::IsMember(CompositingNames()));
  command->add_flag("--json", args->json, "Print the selection as JSON (docs/JsonOutput.md) instead of text");
  AddThreadsOption(*command, args->threads);
  command->callback([args, command] { RunSelect(*args, *command); });
}

} // namespace tfad::cli
