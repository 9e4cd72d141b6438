#include "emulator/rtde_server.h"

#include <chrono>
#include <map>

#include "rtde/rtde_setup.h"
#include "rtde/rtde_stream_reader.h"
#include "rtde/rtde_text_message.h"

namespace busboy {
namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

// A setup's reply slots: each name's canonical type, or NOT_FOUND.
std::vector<RtdeSetupSlot> slotsFor(const std::vector<std::string>& names, bool outputs) {
  std::vector<RtdeSetupSlot> slots;
  for (const std::string& n : names) {
    const std::optional<RtdeFieldType> t = outputs ? rtdeOutputFieldType(n) : rtdeInputFieldType(n);
    slots.push_back(t ? RtdeSetupSlot::of(*t) : RtdeSetupSlot::notFound());
  }
  return slots;
}

}  // namespace

RtdeServer::RtdeServer(Options options, Outputs outputs, Inputs inputs)
    : options_(std::move(options)),
      outputs_(std::move(outputs)),
      inputs_(std::move(inputs)),
      loop_(options_.port, options_.address, [this](TcpConnection& client) { serve(client); }) {}

void RtdeServer::serve(TcpConnection& client) {
  RtdeStreamReader reader;
  RtdeRecipePtr output;
  std::vector<std::string> output_names;  // the recipe's, asked of the owner for every package
  std::map<std::uint8_t, RtdeRecipePtr> input_recipes;
  std::uint8_t next_input_id = 1;
  double frequency = options_.max_frequency;
  bool streaming = false;
  Clock::time_point next_send = Clock::now();
  const auto reply = [&](const Bytes& b) { return client.sendAll(b, 1000ms).ok(); };
  while (!loop_.sessionOver()) {
    // Wait for the client at most until the next data package is due.
    const auto wait = streaming
                          ? std::max(0ms, std::chrono::duration_cast<std::chrono::milliseconds>(
                                              next_send - Clock::now()))
                          : 20ms;
    Bytes got;
    const NetResult r = client.receiveSome(got, 4096, wait);
    if (r.status == NetStatus::Closed || r.status == NetStatus::Error) return;
    try {
      reader.feed(got);
      while (std::optional<Bytes> p = reader.next()) {
        const auto type = static_cast<RtdePackageType>((*p)[2]);
        bool ok = true;
        switch (type) {
          case RtdePackageType::RequestProtocolVersion:
            ok = reply(
                RtdeRequestProtocolVersionReply{RtdeRequestProtocolVersion::parse(*p).version == 2}
                    .serialize());
            break;
          case RtdePackageType::GetUrControlVersion:
            RtdeGetUrControlVersion::parse(*p);
            ok = reply(options_.version.serialize());
            break;
          case RtdePackageType::SetupOutputs: {
            const RtdeSetupOutputs setup = RtdeSetupOutputs::parse(*p);
            RtdeSetupOutputsReply answer;
            answer.types = slotsFor(setup.names, true);
            answer.recipe_id = 1;
            if (setup.frequency > options_.max_frequency || !answer.accepted())
              answer.recipe_id = 0;
            if (answer.recipe_id == 1) {
              output = answer.recipeFor(setup.names);
              output_names = setup.names;
              frequency = setup.frequency;
            }
            ok = reply(answer.serialize());
            break;
          }
          case RtdePackageType::SetupInputs: {
            const RtdeSetupInputs setup = RtdeSetupInputs::parse(*p);
            RtdeSetupInputsReply answer;
            answer.types = slotsFor(setup.names, false);
            answer.recipe_id = next_input_id;
            if (answer.accepted()) {
              input_recipes[next_input_id++] = answer.recipeFor(setup.names);
            } else {
              answer.recipe_id = 0;
            }
            ok = reply(answer.serialize());
            break;
          }
          case RtdePackageType::Start:
            RtdeStart::parse(*p);
            streaming = output != nullptr;
            next_send = Clock::now();
            ok = reply(RtdeStartReply{streaming}.serialize());
            break;
          case RtdePackageType::Pause:
            RtdePause::parse(*p);
            streaming = false;
            ok = reply(RtdePauseReply{true}.serialize());
            break;
          case RtdePackageType::DataPackage: {
            const auto recipe = input_recipes.find(p->size() > 3 ? (*p)[3] : 0);
            if (recipe == input_recipes.end()) {
              ok = reply(RtdeTextMessage{"data package for an input recipe that was not set up",
                                         "busboy-ursim", RtdeTextLevel::Error}
                             .serialize());
            } else if (inputs_) {
              inputs_(RtdeDataPackage::parse(*p, recipe->second));
            }
            break;
          }
          default:
            ok = reply(
                RtdeTextMessage{"package " + rtdeTypeName((*p)[2]) + " is not for the controller",
                                "busboy-ursim", RtdeTextLevel::Error}
                    .serialize());
        }
        if (!ok) return;
      }
    } catch (const ProtocolError& e) {
      // What a controller does with garbage: says so and hangs up.
      reply(RtdeTextMessage{std::string(e.what()).substr(0, 255), "busboy-ursim",
                            RtdeTextLevel::Exception}
                .serialize());
      return;
    }
    if (streaming && Clock::now() >= next_send) {
      RtdeDataPackage out(output);
      const std::vector<RtdeRecipe::Field>& fields = output->fields();
      const std::vector<RtdeValue> values =
          outputs_ ? outputs_(output_names) : std::vector<RtdeValue>{};
      for (std::size_t k = 0; k < fields.size(); ++k) {
        const RtdeRecipe::Field& f = fields[k];
        RtdeValue v = rtdeDefaultValue(f.type);
        if (k < values.size() && rtdeValueType(values[k]) == f.type) {
          v = values[k];
        } else if (outputs_) {
          ++wrong_;
        }
        out.set(f.name, v);
      }
      if (!reply(out.serialize())) return;
      ++sent_;
      next_send += std::chrono::duration_cast<Clock::duration>(
          std::chrono::duration<double>(1.0 / frequency));
      if (next_send < Clock::now() - 1s) next_send = Clock::now();  // fell far behind: no burst
    }
  }
}

}  // namespace busboy
