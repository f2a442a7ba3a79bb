#include "hexswarm/view/view_api.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "hexswarm/view/page_assets.h"
#include "hexswarm/view/view_channel.h"

namespace hexswarm::view {
namespace {

class FakeSource : public ViewSource {
 public:
  void Attach(FoxgloveServer*) override {}
  void Detach() override {}
  void Run() override {}
  void RequestStop() override {}
  std::string InfoJson() const override { return "{\"mode\":\"fake\"}"; }
  std::string FrameJson(std::optional<std::int64_t> step) const override {
    return "{\"step\":" + (step ? std::to_string(*step) : std::string("null")) + "}";
  }
  std::string Control(const ControlRequest& r) override {
    last = r;
    if (r.step && *r.step == 666) throw ViewError("cannot seek there");
    return InfoJson();
  }
  ControlRequest last;
};

HttpRequest Post(const char* target, bool header = true) {
  HttpRequest r = ParseRequestTarget("POST", target);
  if (header) r.headers[kControlHeader] = "1";
  return r;
}

TEST(HttpTarget, SplitsPathAndDecodesQuery) {
  const HttpRequest r = ParseRequestTarget("GET", "/api/fr%61me?step=12&x=a+b%2Fc&flag&bad=%zz");
  EXPECT_EQ(r.path, "/api/frame");
  EXPECT_EQ(r.query.at("step"), "12");
  EXPECT_EQ(r.query.at("x"), "a b/c");
  EXPECT_EQ(r.query.at("flag"), "");
  EXPECT_EQ(r.query.at("bad"), "%zz");
  EXPECT_TRUE(ParseRequestTarget("GET", "/").query.empty());
}

TEST(ViewApi, ServesThePageFromTheBinary) {
  FakeSource s;
  const HttpResponse index = HandleViewRequest(ParseRequestTarget("GET", "/"), s);
  EXPECT_EQ(index.status, 200);
  EXPECT_EQ(index.content_type, "text/html; charset=utf-8");
  EXPECT_NE(index.body.find("<canvas"), std::string::npos);
  EXPECT_EQ(index.body, std::string(FindPageAsset("/index.html")->body));
  const HttpResponse js = HandleViewRequest(ParseRequestTarget("GET", "/js/main.js"), s);
  EXPECT_EQ(js.content_type, "text/javascript; charset=utf-8");
  EXPECT_EQ(HandleViewRequest(ParseRequestTarget("GET", "/nothing.html"), s).status, 404);
  EXPECT_EQ(HandleViewRequest(ParseRequestTarget("DELETE", "/"), s).status, 405);
  // Nothing of the page is fetched from elsewhere.
  for (const PageAsset& a : PageAssets()) {
    EXPECT_EQ(a.body.find("http://"), std::string_view::npos) << a.path;
    EXPECT_EQ(a.body.find("https://"), std::string_view::npos) << a.path;
  }
}

TEST(ViewApi, InfoFrameAndControl) {
  FakeSource s;
  EXPECT_EQ(HandleViewRequest(ParseRequestTarget("GET", "/api/info"), s).body, "{\"mode\":\"fake\"}");
  EXPECT_EQ(HandleViewRequest(ParseRequestTarget("GET", "/api/frame?step=4"), s).body, "{\"step\":4}");
  EXPECT_EQ(HandleViewRequest(ParseRequestTarget("GET", "/api/frame"), s).body, "{\"step\":null}");
  EXPECT_EQ(HandleViewRequest(Post("/api/control?step=9&play=0&rate=2.5"), s).status, 200);
  EXPECT_EQ(*s.last.step, 9);
  EXPECT_FALSE(*s.last.playing);
  EXPECT_DOUBLE_EQ(*s.last.rate, 2.5);
}

TEST(ViewApi, RefusesBadParametersNamingThem) {
  FakeSource s;
  const auto error = [&](const HttpRequest& r, int status) {
    const HttpResponse got = HandleViewRequest(r, s);
    EXPECT_EQ(got.status, status) << got.body;
    return nlohmann::json::parse(got.body)["error"].get<std::string>();
  };
  EXPECT_NE(error(ParseRequestTarget("GET", "/api/frame?step=-1"), 400).find("'step': '-1'"), std::string::npos);
  EXPECT_NE(error(ParseRequestTarget("GET", "/api/frame?step=3x"), 400).find("'step'"), std::string::npos);
  EXPECT_NE(error(Post("/api/control?rate=0"), 400).find("'rate': '0'"), std::string::npos);
  EXPECT_NE(error(Post("/api/control?play=yes"), 400).find("0 or 1"), std::string::npos);
  EXPECT_NE(error(Post("/api/control?step=666"), 400).find("cannot seek there"), std::string::npos);
  EXPECT_NE(error(Post("/api/control?step=1", false), 403).find("X-Hexswarm-View"), std::string::npos);
  EXPECT_EQ(HandleViewRequest(ParseRequestTarget("GET", "/api/control"), s).status, 405);
  EXPECT_EQ(HandleViewRequest(ParseRequestTarget("GET", "/api/nothing"), s).status, 404);
}

}  // namespace
}  // namespace hexswarm::view
