// Binary encodings of part lists, motions and sequences (see project_codec.h).
#include "project_codec.h"

#include <algorithm>

namespace unbolt::model::codec {

void ByteWriter::putParts(const std::vector<std::uint32_t>& parts)
{
    put(std::uint32_t(parts.size()));
    for (std::uint32_t p : parts)
        put(p);
}

void ByteWriter::putString(const std::string& text)
{
    put(std::uint32_t(text.size()));
    m_bytes.insert(m_bytes.end(), text.begin(), text.end());
}

void ByteWriter::putMotion(const Motion& motion)
{
    put(std::uint8_t(motion.source));
    put(std::int64_t(motion.sample));
    put(std::uint32_t(motion.segments.size()));
    for (const gpu::PathSegment& s : motion.segments) {
        put(s.direction.x());
        put(s.direction.y());
        put(s.direction.z());
        put(s.length);
    }
}

std::size_t ByteReader::takeCount(std::size_t itemSize)
{
    const std::uint32_t n = take<std::uint32_t>();
    if (std::size_t(n) * itemSize > m_bytes.size() - m_offset)
        throw CodecError("count larger than the data");
    return n;
}

std::vector<std::uint32_t> ByteReader::takeParts()
{
    std::vector<std::uint32_t> parts(takeCount(4));
    for (std::uint32_t& p : parts)
        p = take<std::uint32_t>();
    return parts;
}

std::string ByteReader::takeString()
{
    const std::size_t n = takeCount(1);
    std::string text(reinterpret_cast<const char*>(m_bytes.data() + m_offset), n);
    m_offset += n;
    return text;
}

Motion ByteReader::takeMotion()
{
    Motion m;
    const auto source = take<std::uint8_t>();
    if (source > std::uint8_t(MotionSource::Path))
        throw CodecError("unknown motion source");
    m.source = MotionSource(source);
    m.sample = take<std::int64_t>();
    m.segments.resize(takeCount(32));
    for (gpu::PathSegment& s : m.segments) {
        const double x = take<double>(), y = take<double>(), z = take<double>();
        s.direction = Eigen::Vector3d(x, y, z);
        s.length = take<double>();
        if (!s.direction.allFinite() || !(s.length >= 0))
            throw CodecError("bad motion segment");
    }
    return m;
}

void ByteReader::expectEnd() const
{
    if (m_offset != m_bytes.size())
        throw CodecError("trailing bytes");
}

namespace {

void checkParts(const std::vector<std::uint32_t>& parts, std::size_t partCount, bool sorted)
{
    for (std::size_t i = 0; i < parts.size(); ++i)
        if (parts[i] >= partCount || (sorted && i > 0 && parts[i - 1] >= parts[i]))
            throw CodecError("bad part list");
}

}  // namespace

std::vector<std::uint8_t> encodeParts(const std::vector<std::uint32_t>& parts)
{
    ByteWriter w;
    w.putParts(parts);
    return w.bytes();
}

std::vector<std::uint32_t> decodeParts(std::span<const std::uint8_t> bytes, std::size_t partCount)
{
    ByteReader r(bytes);
    std::vector<std::uint32_t> parts = r.takeParts();
    r.expectEnd();
    checkParts(parts, partCount, true);
    return parts;
}

std::vector<std::uint8_t> encodeMotion(const Motion& motion)
{
    ByteWriter w;
    w.putMotion(motion);
    return w.bytes();
}

Motion decodeMotion(std::span<const std::uint8_t> bytes)
{
    ByteReader r(bytes);
    Motion m = r.takeMotion();
    r.expectEnd();
    return m;
}

std::vector<std::uint8_t> encodePlan(const PlanResult& plan)
{
    ByteWriter w;
    w.put(std::uint32_t(plan.steps.size()));
    for (const PlanStep& s : plan.steps) {
        w.putParts(s.parts);
        w.putMotion(s.motion);
        w.putParts(s.blockers);
        w.put(std::int32_t(s.parent));
        w.put(std::int32_t(s.depth));
    }
    w.putParts(plan.remaining);
    w.put(std::uint32_t(plan.stuck.size()));
    for (const StuckUnit& u : plan.stuck) {
        w.putParts(u.parts);
        w.putParts(u.blockedBy);
        w.put(std::uint8_t(u.reason));
        w.put(std::uint8_t(u.best.has_value()));
        if (u.best) {
            w.putMotion(u.best->motion);
            w.putParts(u.best->blockers);
        }
        w.put(std::int32_t(u.parent));
    }
    w.put(std::uint8_t(plan.interlocking.has_value()));
    if (plan.interlocking) {
        w.putParts(plan.interlocking->parts);
        w.put(std::uint8_t(plan.interlocking->verified));
    }
    w.putParts(plan.addedForStability);
    w.put(std::uint32_t(plan.notes.size()));
    for (const PlannerNote& note : plan.notes)
        w.putString(note.text);
    w.put(std::int32_t(plan.peelRounds));
    // The notes' kinds and parts follow the rest, so that a plan saved before they were kept
    // still reads (its notes are text only).
    for (const PlannerNote& note : plan.notes) {
        w.put(std::uint8_t(note.kind));
        w.putParts(note.parts);
        w.put(std::uint32_t(note.pairs.size()));
        for (const InseparablePair& pair : note.pairs) {
            w.putParts(pair.first);
            w.putParts(pair.second);
        }
    }
    return w.bytes();
}

PlanResult decodePlan(std::span<const std::uint8_t> bytes, std::size_t partCount)
{
    ByteReader r(bytes);
    PlanResult plan;
    auto parts = [&](bool sorted) {
        std::vector<std::uint32_t> list = r.takeParts();
        checkParts(list, partCount, sorted);
        return list;
    };
    plan.steps.resize(r.takeCount(4 + 13 + 4 + 8));
    for (PlanStep& s : plan.steps) {
        s.parts = parts(true);
        s.motion = r.takeMotion();
        s.blockers = parts(false);
        s.parent = r.take<std::int32_t>();
        s.depth = r.take<std::int32_t>();
        if (s.parent < -1 || s.parent >= int(plan.steps.size()) || s.depth < 0)
            throw CodecError("bad step nesting");
    }
    plan.remaining = parts(false);
    plan.stuck.resize(r.takeCount(4 + 4 + 2 + 4));
    for (StuckUnit& u : plan.stuck) {
        u.parts = parts(true);
        u.blockedBy = parts(false);
        const auto reason = r.take<std::uint8_t>();
        if (reason > std::uint8_t(StuckReason::WouldLeaveFloating))
            throw CodecError("bad stuck reason");
        u.reason = StuckReason(reason);
        if (r.take<std::uint8_t>()) {
            CandidateMotion best;
            best.motion = r.takeMotion();
            best.blockers = parts(false);
            u.best = std::move(best);
        }
        u.parent = r.take<std::int32_t>();
    }
    if (r.take<std::uint8_t>()) {
        InterlockingGroup group;
        group.parts = parts(false);
        group.verified = r.take<std::uint8_t>() != 0;
        plan.interlocking = std::move(group);
    }
    plan.addedForStability = parts(false);
    plan.notes.resize(r.takeCount(4));
    for (PlannerNote& note : plan.notes)
        note.text = r.takeString();
    plan.peelRounds = r.take<std::int32_t>();
    for (PlannerNote& note : plan.notes) {
        if (r.atEnd())
            break;
        const auto kind = r.take<std::uint8_t>();
        if (kind > std::uint8_t(NoteKind::InseparablePairs))
            throw CodecError("bad note kind");
        note.kind = NoteKind(kind);
        note.parts = parts(true);
        note.pairs.resize(r.takeCount(8));
        for (InseparablePair& pair : note.pairs) {
            pair.first = parts(true);
            pair.second = parts(true);
        }
    }
    r.expectEnd();
    return plan;
}

}  // namespace unbolt::model::codec
