// The string field type: set/force rules, literal printing, journal and snapshot round trips.
// References: the values written are the values read back (identity), byte for byte.
#include <gtest/gtest.h>

#include "kernel/csv_recorder.h"
#include "kernel/field_string.h"
#include "kernel/journal.h"
#include "kernel/simulator.h"
#include "tests/test_support.h"

namespace leme {

namespace {

class Port : public Model {
  public:
    using Model::Model;
    void publish(Publisher& p) override {
        p.field("P_Device", device,
                {.description = "a device path",
                 .kind = FieldKind::Parameter,
                 .state = true,
                 .refusal = [this] { return open ? std::string("the port is open") : ""; }});
        p.field("Y_Status", status, {.kind = FieldKind::Output});
        p.entryPoint(
            "Step", [this] { status = device; }, "copy the device to the status");
    }
    FieldString device{"/dev/null"};
    FieldString status;
    bool open = false;
};

struct OnePort {
    std::unique_ptr<Simulator> sim = std::make_unique<Simulator>();
    Port* port = nullptr;
    OnePort() {
        port = static_cast<Port*>(&sim->addModel(std::make_unique<Port>("S")));
        sim->configure();
        sim->connect();
        sim->initialise();
    }
};

Literal lit(std::string_view text) { return *parseLiteral(text); }

}  // namespace

TEST(StringField, TypeAndDefault) {
    OnePort t;
    const Field* f = t.sim->findField("S.P_Device");
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(f->type(), FieldType::String);
    EXPECT_EQ(fieldTypeName(f->type(), f->count()), "string");
    EXPECT_TRUE(f->isScalar());
    EXPECT_EQ(f->valueText(), "\"/dev/null\"");
}

TEST(StringField, SetsQuotedAndBareText) {
    OnePort t;
    Field* f = t.sim->findField("S.P_Device");
    ASSERT_TRUE(f->set(lit("/dev/pts/3")));  // a bare path, as on the command line
    EXPECT_EQ(t.port->device.view(), "/dev/pts/3");
    ASSERT_TRUE(f->set(lit(R"("COM 3 \"left\" \\ #2")")));
    EXPECT_EQ(t.port->device.view(), R"(COM 3 "left" \ #2)");
    // Printing gives the quoted form, which parses back to the same text.
    EXPECT_EQ(f->valueText(), R"("COM 3 \"left\" \\ #2")");
    EXPECT_EQ(parseLiteral(f->valueText())->items.front(), t.port->device.view());
}

TEST(StringField, RefusesListsLongTextAndWhileLocked) {
    OnePort t;
    Field* f = t.sim->findField("S.P_Device");
    Result list = f->set(lit("[1,2]"));
    EXPECT_FALSE(list);
    EXPECT_NE(list.message.find("S.P_Device"), std::string::npos);
    // FieldString::kMaxLength characters fit, one more does not.
    EXPECT_TRUE(f->set(lit(std::string(FieldString::kMaxLength, 'a'))));
    Result tooLong = f->set(lit(std::string(FieldString::kMaxLength + 1, 'b')));
    EXPECT_FALSE(tooLong);
    EXPECT_NE(tooLong.message.find("255"), std::string::npos);
    EXPECT_EQ(t.port->device.view(), std::string(FieldString::kMaxLength, 'a'));

    t.port->open = true;
    Result locked = f->set(lit("/dev/ttyACM0"));
    EXPECT_FALSE(locked);
    EXPECT_EQ(locked.message, "S.P_Device: the port is open");
    EXPECT_FALSE(f->force(lit("/dev/ttyACM0")));
    t.port->open = false;
    EXPECT_TRUE(f->set(lit("/dev/ttyACM0")));
}

TEST(StringField, ForceAndUnforceGiveBackTheValue) {
    OnePort t;
    Field* f = t.sim->findField("S.P_Device");
    ASSERT_TRUE(f->force(lit("\"/dev/ttyUSB1\"")));
    EXPECT_EQ(t.port->device.view(), "/dev/ttyUSB1");
    EXPECT_FALSE(f->set(lit("/dev/x")));  // forced: set refused (thesis Fig 5.9)
    ASSERT_TRUE(f->unforce());
    EXPECT_EQ(t.port->device.view(), "/dev/null");
}

TEST(StringField, LinksCopyTheText) {
    auto sim = std::make_unique<Simulator>();
    auto* a = static_cast<Port*>(&sim->addModel(std::make_unique<Port>("A")));
    sim->configure();
    sim->connect();
    sim->initialise();
    a->device.assign("/dev/pts/7");
    sim->findEntryPoint("A.Step")->body();
    EXPECT_EQ(sim->findField("A.Y_Status")->valueText(), "\"/dev/pts/7\"");
}

TEST(StringField, JournalRoundTrip) {
    JournalEntry entry{1'500'000'000, {SteeringAction::Set, "S.P_Device", lit("\"/dev/a b\"")}};
    const std::string text = formatJournal({entry});
    std::vector<JournalEntry> back;
    std::string error;
    ASSERT_TRUE(parseJournal(text, "j", back, error)) << error;
    ASSERT_EQ(back.size(), 1U);
    EXPECT_TRUE(back[0].command.value.isString);
    EXPECT_EQ(back[0].command.value.items.front(), "/dev/a b");
}

TEST(StringField, SnapshotRestoresTheText) {
    OnePort t;
    Field* f = t.sim->findField("S.P_Device");
    ASSERT_TRUE(f->set(lit("/dev/pts/9")));
    StateWriter writer;
    t.sim->storeState(writer);
    ASSERT_TRUE(f->set(lit("/dev/other")));
    ASSERT_TRUE(t.sim->restoreState(writer.bytes().data(), writer.bytes().size()));
    EXPECT_EQ(t.port->device.view(), "/dev/pts/9");
}

TEST(StringField, CsvQuotesTheTextAsRfc4180) {
    OnePort t;
    Field* f = t.sim->findField("S.P_Device");
    ASSERT_TRUE(f->set(lit(R"("a,\"b\"")")));
    // RFC 4180: the field in double quotes, an inner quote doubled; the comma stays inside.
    EXPECT_EQ(CsvRecorder::row(0, {f}), "0,\"a,\"\"b\"\"\"");
    const std::vector<const std::byte*> values = {f->effectiveElement(0)};
    EXPECT_EQ(CsvRecorder::row(0, {f}, values), "0,\"a,\"\"b\"\"\"");
}

// "changes" on a string field fires when its text changes, and only then; comparing a string with
// a number is refused with the rule that works.
TEST(StringField, ABreakpointSeesTheTextChange) {
    OnePort t;
    t.sim->scheduler().schedule(
        t.sim->scheduler().addTask("Main", {t.sim->findEntryPoint("S.Step")}), 0, 100'000'000, -1);
    BreakRule rule;
    std::string error;
    ASSERT_TRUE(parseBreakRule("S.Y_Status changes", rule, error)) << error;
    ASSERT_TRUE(t.sim->breakpoints().add(Breakpoint{"device", {rule}, false, true}, *t.sim));
    ASSERT_TRUE(t.sim->run(1'000'000'000));  // "/dev/null" copied at 0: a change from ""
    EXPECT_EQ(t.sim->simulationTime(), 0);
    ASSERT_TRUE(t.sim->run(500'000'000));  // the same text every step: no hit
    EXPECT_EQ(t.sim->simulationTime(), 500'000'000);
    ASSERT_TRUE(t.sim->execute({SteeringAction::Set, "S.P_Device", lit("\"/dev/ttyACM0\"")}));
    ASSERT_TRUE(t.sim->run(1'000'000'000));
    EXPECT_EQ(t.sim->simulationTime(), 600'000'000);  // the next step copies the new text

    BreakRule compare;
    ASSERT_TRUE(parseBreakRule("S.Y_Status > 3", compare, error)) << error;
    const Result refused =
        t.sim->breakpoints().add(Breakpoint{"bad", {compare}, false, true}, *t.sim);
    ASSERT_FALSE(refused);
    EXPECT_NE(refused.message.find("S.Y_Status changes"), std::string::npos) << refused.message;
}

}  // namespace leme
