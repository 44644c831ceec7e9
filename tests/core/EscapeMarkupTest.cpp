// escapeMarkup (core/GridMap.hpp): the five XML / HTML entities, everything else unchanged.
#include <gtest/gtest.h>

#include "mapcomm/core/GridMap.hpp"

TEST(EscapeMarkup, ReplacesTheFiveSpecialCharactersOnly) {
  EXPECT_EQ(mapcomm::escapeMarkup("a<b>&\"c'd"), "a&lt;b&gt;&amp;&quot;c&apos;d");
  EXPECT_EQ(mapcomm::escapeMarkup("mapcomm/run-1 x=2.5e-3"), "mapcomm/run-1 x=2.5e-3");
  EXPECT_EQ(mapcomm::escapeMarkup("&amp;"), "&amp;amp;");  // escaped again, not passed through
  EXPECT_EQ(mapcomm::escapeMarkup(""), "");
}
