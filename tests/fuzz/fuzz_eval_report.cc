// An eval report (a shard of `eval --shard`), read and merged as
// `eval --merge` does, and the shard's "i/N" text.
#include "tests/fuzz/fuzz_support.h"
#include "tracking/eval/eval_job.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace rgbd;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::filesystem::path file = fuzz::FreshFolder("eval") / "eval.json";
  fuzz::WriteFile(file, text);
  fuzz::Expect([&] { tracking::ReadReportJson(file); });
  fuzz::Expect([&] { tracking::MergeShardFiles({file}); });
  if (size < 64) tracking::ParseShard(text);
  return 0;
}
