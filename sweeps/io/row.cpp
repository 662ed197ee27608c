#include "row.hpp"

#include "csv.hpp"

#include <cmath>

namespace stringbed::sweeps {

double to_lb_per_in(double stiffness_N_per_mm)
{
    const double scaled = stiffness_N_per_mm * 25.4;
    // Near the largest double the product overflows where the result does not: divide first.
    if (!std::isfinite(scaled) && std::isfinite(stiffness_N_per_mm)) return stiffness_N_per_mm / 4.4482216152605 * 25.4;
    return scaled / 4.4482216152605;
}

bool is_timing_column(std::string_view name)
{
    return name.size() >= 3 && name.substr(name.size() - 3) == "_ms";
}

SceneFigures scene_figures(const Scene& scene)
{
    return {pattern_stats(scene.bed), scene.load.at};
}

std::string parameter_cell(const nlohmann::json& value)
{
    if (value.is_string()) {
        return value.get<std::string>();
    }
    if (value.is_boolean()) {
        return value.get<bool>() ? "true" : "false";
    }
    if (value.is_number_integer()) {
        return value.is_number_unsigned()
                   ? format_number(static_cast<long long>(value.get<unsigned long long>()))
                   : format_number(value.get<long long>());
    }
    if (value.is_number_float()) {
        return format_number(value.get<double>());
    }
    if (value.is_null()) {
        return {};  // a list path that the point's entry does not set and the base has not
    }
    return value.dump();
}

std::vector<std::string> points_fields(const PointRecord& record)
{
    std::vector<std::string> fields;
    fields.reserve(point_key_columns.size() + record.values.size() + result_columns.size());
    fields.push_back(format_number(static_cast<long long>(record.index)));
    fields.push_back(record.parameter_hash);
    for (const auto& value : record.values) {
        fields.push_back(parameter_cell(value));
    }
    fields.push_back(record.status);
    fields.push_back(record.message);

    const Result& r = record.result;
    const bool ok = record.ok();
    const auto real = [ok](double v) { return ok ? format_number(v) : std::string(); };
    const auto count = [ok](int v) { return ok ? format_number(static_cast<long long>(v)) : std::string(); };
    fields.push_back(real(r.stiffness_N_per_mm));
    fields.push_back(real(to_lb_per_in(r.stiffness_N_per_mm)));
    fields.push_back(real(r.deflection_mm));
    fields.push_back(real(r.max_slide_mm));
    fields.push_back(count(r.slipped));
    fields.push_back(count(r.crossings));
    const auto& scene = record.scene;
    fields.push_back(scene ? format_number(scene->pattern.mean_main_spacing_mm) : std::string());
    fields.push_back(scene ? format_number(scene->pattern.mean_cross_spacing_mm) : std::string());
    fields.push_back(scene ? format_number(scene->pattern.area_mm2) : std::string());
    fields.push_back(scene ? format_number(static_cast<long long>(scene->load_at.main)) : std::string());
    fields.push_back(scene ? format_number(static_cast<long long>(scene->load_at.cross)) : std::string());
    fields.push_back(count(r.increments));
    fields.push_back(count(r.factorizations));
    fields.push_back(count(r.solves));
    fields.push_back(real(r.stiffness_error));
    fields.push_back(real(r.deflection_error));
    fields.push_back(real(r.residual));
    fields.push_back(real(r.condition));
    fields.push_back(r.plan);
    fields.push_back(format_number(record.wall_ms));
    return fields;
}

std::string field_rows(const PointRecord& record)
{
    std::string text;
    if (!record.ok()) {
        return text;
    }
    const std::string point = format_number(static_cast<long long>(record.index));
    for (const NodeResult& node : record.result.field) {
        text += csv_row({point, format_number(static_cast<long long>(node.at.main)),
                         format_number(static_cast<long long>(node.at.cross)),
                         format_number(node.x_mm), format_number(node.y_mm),
                         format_number(node.ux_mm), format_number(node.uy_mm),
                         format_number(node.uz_mm), node.slipped ? "1" : "0"});
    }
    return text;
}

std::string curve_rows(const PointRecord& record)
{
    std::string text;
    if (!record.ok()) {
        return text;
    }
    const std::string point = format_number(static_cast<long long>(record.index));
    long long step = 0;
    for (const CurvePoint& p : record.result.curve) {
        text += csv_row({point, format_number(step++), format_number(p.force_N),
                         format_number(p.deflection_mm)});
    }
    return text;
}

}  // namespace stringbed::sweeps
