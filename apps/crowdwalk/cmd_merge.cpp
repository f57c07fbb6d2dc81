// crowdwalk merge DIR... --out DIR: join the folders of the shards of one sweep into one folder
// equal to the unsharded sweep's (refusing shards of different sweeps, doc/eval.md).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "crowdwalk/eval/merge.hpp"

namespace crowdwalk::app {

void add_merge_command(CLI::App& app) {
  struct Options {
    std::vector<std::string> shards;
    std::string out;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("merge", "Join the shard folders of one sweep into one sweep folder");
  cmd->add_option("shards", o->shards, "Shard folders (crowdwalk sweep --shard i/n --out DIR)")->required();
  cmd->add_option("--out", o->out, "The merged sweep folder (new or empty)")->required();
  cmd->callback([o] {
    std::vector<std::filesystem::path> dirs(o->shards.begin(), o->shards.end());
    const eval::MergeResult r = eval::merge_sweeps(dirs, o->out);
    std::printf("merged %td shards: %td runs into %s/runs.csv\n", r.shards, r.runs, o->out.c_str());
  });
}

}  // namespace crowdwalk::app
