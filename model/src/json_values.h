// The JSON forms of plain values that the model's JSON writers share (the sequence JSON, the
// project file's step views, the web manual's data).
#pragma once

#include <Eigen/Core>
#include <QJsonArray>

#include <cstdint>
#include <vector>

namespace unbolt::model::detail {

inline QJsonArray vectorJson(const Eigen::Vector3d& v)
{
    return {v.x(), v.y(), v.z()};
}

inline QJsonArray partsJson(const std::vector<std::uint32_t>& parts)
{
    QJsonArray list;
    for (std::uint32_t p : parts)
        list.append(qint64(p));
    return list;
}

}  // namespace unbolt::model::detail
