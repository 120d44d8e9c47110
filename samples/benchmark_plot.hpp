// This file is part of the beem module. See README.md at the top of the repository.
//
// Line charts drawn with OpenCV's own drawing functions, so that the samples need no plotting
// package: panels with a log-scale time axis shared by all of them (beem_benchmark), or each with a
// linear y axis of its own (beem_learn_prior's plots of the priors).
#ifndef BEEM_SAMPLES_BENCHMARK_PLOT_HPP
#define BEEM_SAMPLES_BENCHMARK_PLOT_HPP

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

namespace benchmark_plot {

/** One method's line in a panel: points (x, y); on a log y axis a point whose y is not a positive
    finite number is skipped (the method was not run there), on a linear one a non-finite y. */
struct Series {
    std::string name;
    cv::Scalar color;
    int thickness = 2;
    std::vector<cv::Point2d> points;
    std::vector<bool> filled;  //!< per point: filled marker (e.g. success >= 50%) or hollow
    bool markers = true;       //!< false: the line alone (a curve of many points)
};

struct Panel {
    std::string title, xLabel;
    bool logX = false;
    std::vector<double> xTicks;  //!< labelled x positions (the grid values); their range is the x axis'
    std::vector<Series> series;
    /** true: the y axis is the log-scale time axis (ms) shared by every such panel; false: a linear
        axis over [yMin, yMax], labelled at yTicks, titled yLabel. */
    bool logY = true;
    double yMin = 0, yMax = 1;
    std::vector<double> yTicks;
    std::string yLabel = "ms";
};

inline bool plottable(double ms) { return std::isfinite(ms) && ms > 0; }
inline bool plottable(const Panel& p, double y) { return p.logY ? plottable(y) : std::isfinite(y); }

inline std::string formatNumber(double v) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%g", v);
    return buf;
}

inline void putCentered(cv::Mat& img, const std::string& text, cv::Point centre, double scale,
                        int thickness = 1) {
    int baseline = 0;
    const cv::Size s = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, thickness, &baseline);
    cv::putText(img, text, cv::Point(centre.x - s.width / 2, centre.y + s.height / 2),
                cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar::all(0), thickness, cv::LINE_AA);
}

inline void drawMarker(cv::Mat& img, cv::Point p, const cv::Scalar& color, bool filled) {
    if (filled) {
        cv::circle(img, p, 5, color, cv::FILLED, cv::LINE_AA);
    } else {
        cv::circle(img, p, 5, cv::Scalar::all(255), cv::FILLED, cv::LINE_AA);
        cv::circle(img, p, 5, color, 2, cv::LINE_AA);
    }
}

/** Draws @p panels side by side, those with logY on one shared log-scale time axis (whole decades
    covering every point, so that the panels compare at a glance), the others each on its own linear
    axis; a legend of the series names (each name once, in order of appearance) at the right, and
    @p legendNote, when not empty, after a hollow marker below it. */
inline cv::Mat drawPlot(const std::vector<Panel>& panels, const std::string& title,
                        const std::string& legendNote) {
    const int panelW = 560, panelH = 500, left = 80, right = 20, top = 70, bottom = 60, legendW = 230;
    const int width = (int)panels.size() * (left + panelW + right) + legendW, height = top + panelH + bottom;
    cv::Mat img(height, width, CV_8UC3, cv::Scalar::all(255));
    putCentered(img, title, cv::Point(width / 2, 22), 0.7, 2);

    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (const Panel& p : panels)
        for (const Series& s : p.series)
            for (const cv::Point2d& q : s.points)
                if (p.logY && plottable(q.y)) {
                    lo = std::min(lo, q.y);
                    hi = std::max(hi, q.y);
                }
    if (!(lo <= hi)) lo = hi = 1;
    const double decLo = std::floor(std::log10(lo)), decHi = std::max(decLo + 1, std::ceil(std::log10(hi)));

    for (size_t k = 0; k < panels.size(); k++) {
        const Panel& p = panels[k];
        const int x0 = (int)k * (left + panelW + right) + left, y0 = top;
        const cv::Rect frame(x0, y0, panelW, panelH);
        auto fx = [&](double x) { return p.logX ? std::log10(x) : x; };
        double xmin = HUGE_VAL, xmax = -HUGE_VAL;
        for (double t : p.xTicks) {
            xmin = std::min(xmin, fx(t));
            xmax = std::max(xmax, fx(t));
        }
        if (!(xmin < xmax)) {  // one grid value only: centre it
            xmin -= 1;
            xmax += 1;
        }
        const double pad = 0.05 * (xmax - xmin);
        auto px = [&](double x) {
            return x0 + (int)std::lround((fx(x) - xmin + pad) / (xmax - xmin + 2 * pad) * panelW);
        };
        const double yRange = p.yMax > p.yMin ? p.yMax - p.yMin : 1;
        auto py = [&](double y) {
            if (!p.logY) {
                const double v = std::min(std::max(y, p.yMin), p.yMax);  // clipped to the frame
                return y0 + panelH - (int)std::lround((v - p.yMin) / yRange * panelH);
            }
            return y0 + panelH - (int)std::lround((std::log10(y) - decLo) / (decHi - decLo) * panelH);
        };
        const auto yLabel = [&](double v, int y) {
            const std::string label = formatNumber(v);
            int baseline = 0;
            const cv::Size s = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, 0.45, 1, &baseline);
            cv::putText(img, label, cv::Point(x0 - 8 - s.width, y + s.height / 2), cv::FONT_HERSHEY_SIMPLEX,
                        0.45, cv::Scalar::all(0), 1, cv::LINE_AA);
        };

        if (p.logY) {
            // Grid: light lines at 2..9 x 10^k, darker at the decades, which carry the labels.
            for (double d = decLo; d < decHi + 0.5; d++) {
                for (int m = 2; m < 10 && d < decHi; m++) {
                    const int y = py(m * std::pow(10.0, d));
                    cv::line(img, cv::Point(x0, y), cv::Point(x0 + panelW, y), cv::Scalar::all(235), 1);
                }
                const int y = py(std::pow(10.0, d));
                cv::line(img, cv::Point(x0, y), cv::Point(x0 + panelW, y), cv::Scalar::all(200), 1);
                yLabel(std::pow(10.0, d), y);
            }
        } else {
            for (double t : p.yTicks) {
                const int y = py(t);
                cv::line(img, cv::Point(x0, y), cv::Point(x0 + panelW, y), cv::Scalar::all(220), 1);
                yLabel(t, y);
            }
        }
        for (double t : p.xTicks) {
            const int x = px(t);
            cv::line(img, cv::Point(x, y0), cv::Point(x, y0 + panelH), cv::Scalar::all(235), 1);
            cv::line(img, cv::Point(x, y0 + panelH), cv::Point(x, y0 + panelH + 5), cv::Scalar::all(0), 1);
            putCentered(img, formatNumber(t), cv::Point(x, y0 + panelH + 18), 0.45);
        }
        cv::rectangle(img, frame, cv::Scalar::all(0), 1);
        putCentered(img, p.title, cv::Point(x0 + panelW / 2, y0 - 20), 0.55, 1);
        putCentered(img, p.xLabel, cv::Point(x0 + panelW / 2, y0 + panelH + 42), 0.5);
        // The y label is written horizontally above the axis labels (Hershey text cannot be rotated),
        // high enough to clear the top decade's label.
        cv::putText(img, p.yLabel, cv::Point(x0 - 45, y0 - 16), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                    cv::Scalar::all(0), 1, cv::LINE_AA);

        // Lines first, then filled markers, then hollow ones: where methods take about the same time,
        // the markers that flag a failure stay visible on top.
        for (int layer = 0; layer < 3; layer++)
            for (const Series& s : p.series) {
                std::vector<cv::Point> pts;
                std::vector<bool> filled;
                for (size_t i = 0; i < s.points.size(); i++)
                    if (plottable(p, s.points[i].y)) {
                        pts.emplace_back(px(s.points[i].x), py(s.points[i].y));
                        filled.push_back(i < s.filled.size() ? s.filled[i] : true);
                    }
                for (size_t i = 0; i < pts.size(); i++) {
                    if (layer == 0 && i > 0)
                        cv::line(img, pts[i - 1], pts[i], s.color, s.thickness, cv::LINE_AA);
                    if (layer > 0 && s.markers && filled[i] == (layer == 1))
                        drawMarker(img, pts[i], s.color, filled[i]);
                }
            }
    }

    // Legend: every series name once, in the order the panels list them.
    const int lx = (int)panels.size() * (left + panelW + right) + 10;
    int ly = top + 10;
    std::vector<std::string> listed;
    for (const Panel& p : panels)
        for (const Series& s : p.series) {
            if (std::find(listed.begin(), listed.end(), s.name) != listed.end()) continue;
            listed.push_back(s.name);
            cv::line(img, cv::Point(lx, ly), cv::Point(lx + 40, ly), s.color, s.thickness, cv::LINE_AA);
            if (s.markers) drawMarker(img, cv::Point(lx + 20, ly), s.color, true);
            cv::putText(img, s.name, cv::Point(lx + 50, ly + 5), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                        cv::Scalar::all(0), 1, cv::LINE_AA);
            ly += 28;
        }
    if (legendNote.empty()) return img;
    ly += 10;
    drawMarker(img, cv::Point(lx + 20, ly), cv::Scalar::all(80), false);
    // The note is wrapped by hand at '\n': putText draws one line.
    size_t start = 0;
    while (start <= legendNote.size()) {
        const size_t end = std::min(legendNote.find('\n', start), legendNote.size());
        cv::putText(img, legendNote.substr(start, end - start), cv::Point(lx + 35, ly + 5),
                    cv::FONT_HERSHEY_SIMPLEX, 0.42, cv::Scalar::all(60), 1, cv::LINE_AA);
        ly += 18;
        start = end + 1;
    }
    return img;
}

/** drawPlot of panels that all have the log-scale time axis. */
inline cv::Mat drawLogTimePlot(const std::vector<Panel>& panels, const std::string& title,
                               const std::string& legendNote) {
    return drawPlot(panels, title, legendNote);
}

}  // namespace benchmark_plot

#endif  // BEEM_SAMPLES_BENCHMARK_PLOT_HPP
