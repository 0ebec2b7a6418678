#include <gtest/gtest.h>

#include <charconv>
#include <sstream>

#include "cellfly/core/io/tradeoff_csv.hpp"

namespace cellfly::core {
namespace {

TEST(TradeoffCsv, CommentsColumnsAndRowsThatRoundTrip) {
  const TimeEnergyTradeoff t = time_energy_tradeoff(EnergyParams{}, 2500.0, 70.0, 7);
  std::istringstream in(tradeoff_csv(t, "unit test"));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "# cellfly time-energy trade-off: unit test");
  std::vector<std::string> data;
  bool columns = false;
  while (std::getline(in, line)) {
    if (line[0] == '#') continue;
    if (!columns) {
      EXPECT_EQ(line, "speed,time,energy");
      columns = true;
      continue;
    }
    data.push_back(line);
  }
  ASSERT_EQ(data.size(), 7u);
  for (std::size_t i = 0; i < data.size(); ++i) {
    double v[3];
    const char* p = data[i].data();
    const char* end = p + data[i].size();
    for (double& x : v) {
      const auto r = std::from_chars(p, end, x);
      ASSERT_EQ(r.ec, std::errc());
      p = r.ptr + (r.ptr < end ? 1 : 0);
    }
    EXPECT_EQ(v[0], t.boundary[i].speed);  // shortest form reads back exactly
    EXPECT_EQ(v[1], t.boundary[i].time);
    EXPECT_EQ(v[2], t.boundary[i].energy);
  }
}

}  // namespace
}  // namespace cellfly::core
