// The one policy of whose commands are applied (engine/control_authority.hpp): requests due at
// their tick, failover to a standby, revert of a handover that did not answer, every change
// announced and recorded.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tecs/engine/control_authority.hpp"

namespace tecs::engine {
namespace {

struct Announced {
  std::int64_t tick;
  std::string active, previous;
  HandoverReason reason;
  std::int64_t request_id;
};
class Recorder final : public AuthorityAnnouncer {
 public:
  void announce(std::int64_t tick, const std::string& active, const std::string& previous, HandoverReason reason,
                std::int64_t request_id) override {
    said.push_back({tick, active, previous, reason, request_id});
  }
  std::vector<Announced> said;
};

TEST(ControlAuthority, TheStartIsAnnouncedAtTickZero) {
  Recorder r;
  ControlAuthority a("reel-controller", {}, &r);
  ASSERT_EQ(r.said.size(), 1u);
  EXPECT_EQ(r.said[0].tick, 0);
  EXPECT_EQ(r.said[0].active, "reel-controller");
  EXPECT_EQ(r.said[0].reason, HandoverReason::start);
  EXPECT_TRUE(a.handovers().empty());
}

// tecs swap sends its request again until the plant answers: the same id is one request.
TEST(ControlAuthority, ARequestSentAgainIsTakenOnce) {
  ControlAuthority a("reel-controller", {});
  for (int i = 0; i < 3; ++i) a.request("reel-controller-passive", 10, 7001);
  EXPECT_EQ(a.due_at(10), "reel-controller-passive");
  a.request("reel-controller", 20, 7002);
  a.request("reel-controller-passive", 30, 7001);  // a late copy of the first: not a third handover
  EXPECT_EQ(a.due_at(20), "reel-controller");
  EXPECT_EQ(a.due_at(30), std::nullopt);
  EXPECT_EQ(a.handovers().size(), 2u);
}

TEST(ControlAuthority, ARequestIsDueAtItsTickAndAnnouncedWhenTheNewSourceAnswers) {
  Recorder r;
  ControlAuthority a("reel-controller", {}, &r);
  a.request("reel-controller-passive", 100, 7);
  EXPECT_FALSE(a.due_at(99));
  EXPECT_EQ(a.due_at(100).value_or(""), "reel-controller-passive");
  EXPECT_FALSE(a.due_at(101)) << "once";
  EXPECT_EQ(a.active(), "reel-controller-passive");
  EXPECT_TRUE(a.awaiting_first_answer());
  EXPECT_EQ(r.said.size(), 1u) << "not announced before its command is applied";
  a.answered();
  a.answered();
  ASSERT_EQ(r.said.size(), 2u);
  EXPECT_EQ(r.said[1].tick, 100);
  EXPECT_EQ(r.said[1].previous, "reel-controller");
  EXPECT_EQ(r.said[1].reason, HandoverReason::requested);
  EXPECT_EQ(r.said[1].request_id, 7);
  ASSERT_EQ(a.handovers().size(), 1u);
  EXPECT_EQ(handovers_json(a.handovers()).dump(),
            R"([{"from":"reel-controller","reason":"requested","request_id":7,"tick":100,"to":"reel-controller-passive"}])");
}

TEST(ControlAuthority, ARequestForTheActiveSourceChangesNothing) {
  ControlAuthority a("reel-controller", {});
  a.request("reel-controller", -1);
  EXPECT_FALSE(a.due_at(5));
  EXPECT_TRUE(a.handovers().empty());
}

// tecs swap --to-source X, X already applied when the request falls due: no handover, but an
// answer naming the request, so that the operator is not left waiting for one.
TEST(ControlAuthority, ARequestForTheActiveSourceIsAnsweredWithoutAHandover) {
  Recorder r;
  ControlAuthority a("reel-controller", {}, &r);
  a.request("reel-controller", 40, 9);
  EXPECT_FALSE(a.due_at(40));
  EXPECT_TRUE(a.handovers().empty());
  ASSERT_EQ(r.said.size(), 2u) << "the start, then the answer";
  EXPECT_EQ(r.said[1].active, "reel-controller");
  EXPECT_EQ(r.said[1].tick, 40);
  EXPECT_EQ(r.said[1].request_id, 9);
}

TEST(ControlAuthority, FailoverGoesToTheFirstStandbyThatAnswered) {
  ControlAuthority a("reel-controller", {"standby-a", "standby-b"});
  EXPECT_EQ(a.on_lost({"other", "standby-b", "standby-a"})->to, "standby-a");
  EXPECT_EQ(a.on_lost({"standby-b"})->to, "standby-b");
  EXPECT_FALSE(a.on_lost({"other"})) << "with standbys named, only one of them";
  EXPECT_FALSE(a.on_lost({}));
  EXPECT_EQ(a.on_lost({"standby-a"})->reason, HandoverReason::failover);
}

// The safety rule: without a declared standby there is no failover, whoever answers; a source
// nobody named (started by hand for a later swap, or anyone on the domain) is never applied
// unasked. A request names it, and a handover keeps both ends named.
TEST(ControlAuthority, WithoutAStandbyNoSourceThatMerelyAnswersTakesOver) {
  ControlAuthority a("reel-controller", {});
  EXPECT_FALSE(a.on_lost({"intruder"})) << "an unnamed source got the actuators";
  EXPECT_FALSE(a.on_lost({"intruder", "reel-controller-standby"})) << "no standby was declared";
  EXPECT_TRUE(a.named("reel-controller"));
  EXPECT_FALSE(a.named("intruder"));
  a.request("intruder", 40);
  EXPECT_TRUE(a.named("intruder")) << "asked for by a request";
  ASSERT_TRUE(a.due_at(40));
  EXPECT_TRUE(a.named("reel-controller")) << "the one before stays named (a revert goes back to it)";
  EXPECT_FALSE(a.on_lost({"reel-controller"})) << "not a standby either: no failover back to it";
  const ControlAuthority with_standby("reel-controller", {"reel-controller-standby"});
  EXPECT_TRUE(with_standby.named("reel-controller-standby"));
  EXPECT_FALSE(with_standby.named("intruder"));
}

TEST(ControlAuthority, ARevertGoesBackOnlyFromAHandoverThatHasNotAnswered) {
  Recorder r;
  ControlAuthority a("reel-controller", {}, &r);
  EXPECT_FALSE(a.on_overdue({"reel-controller"})) << "nothing was handed over";
  a.request("new", 10, 3);
  a.due_at(10);
  EXPECT_FALSE(a.on_overdue({"other"})) << "the previous one must answer";
  const auto back = a.on_overdue({"reel-controller"});
  ASSERT_TRUE(back);
  EXPECT_EQ(back->to, "reel-controller");
  a.change(12, back->to, back->reason);
  EXPECT_EQ(a.active(), "reel-controller");
  EXPECT_FALSE(a.awaiting_first_answer());
  ASSERT_EQ(r.said.size(), 2u);
  EXPECT_EQ(r.said[1].reason, HandoverReason::reverted);
  EXPECT_EQ(r.said[1].request_id, 3) << "the revert names the request it answers";
  ASSERT_EQ(a.handovers().size(), 2u);
  EXPECT_EQ(a.handovers()[1].tick, 12);
}

}  // namespace
}  // namespace tecs::engine
