// octotrav._core: the compiled, private half of the Python package. It binds the C++ client
// and converts to and from numpy; the package octotrav wraps it in the public API.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "octotrav_client/Client.h"

namespace py = pybind11;
using octotrav::client::Client;
using octotrav::client::ClientOptions;
using octotrav::client::Point;
using octotrav::client::Pose;
using octotrav::client::Voxel;

namespace {

std::vector<Point> toPoints(const py::array_t<double, py::array::c_style | py::array::forcecast>& a,
                            const char* what) {
  if (a.ndim() != 2 || a.shape(1) != 3) {
    throw py::value_error(std::string(what) + ": expected an N x 3 array, got shape with " +
                          std::to_string(a.ndim()) + " dimensions");
  }
  auto r = a.unchecked<2>();
  std::vector<Point> out(static_cast<std::size_t>(a.shape(0)));
  for (py::ssize_t i = 0; i < a.shape(0); ++i) out[i] = {r(i, 0), r(i, 1), r(i, 2)};
  return out;
}

Pose toPose(const std::vector<double>& v, const char* what) {
  if (v.size() != 7) {
    throw py::value_error(std::string(what) + ": expected 7 numbers x, y, z, qw, qx, qy, qz");
  }
  Pose p;
  p.x = v[0];
  p.y = v[1];
  p.z = v[2];
  p.qw = v[3];
  p.qx = v[4];
  p.qy = v[5];
  p.qz = v[6];
  return p;
}

/// Voxels as a dict of columns; the package turns it into a structured array.
py::dict voxelColumns(const std::vector<Voxel>& voxels) {
  const auto n = static_cast<py::ssize_t>(voxels.size());
  py::array_t<double> xyz({n, py::ssize_t{3}});
  py::array_t<int8_t> state(n);
  py::array_t<float> t(n), sigma2(n);
  py::array_t<uint8_t> flags(n), found(n);
  py::array_t<uint16_t> key({n, py::ssize_t{3}});
  auto X = xyz.mutable_unchecked<2>();
  auto K = key.mutable_unchecked<2>();
  auto S = state.mutable_unchecked<1>();
  auto T = t.mutable_unchecked<1>();
  auto V = sigma2.mutable_unchecked<1>();
  auto F = flags.mutable_unchecked<1>();
  auto Q = found.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const Voxel& v = voxels[static_cast<std::size_t>(i)];
    X(i, 0) = v.x;
    X(i, 1) = v.y;
    X(i, 2) = v.z;
    for (int k = 0; k < 3; ++k) K(i, k) = v.key[k];
    S(i) = static_cast<int8_t>(v.state);
    T(i) = v.t;
    V(i) = v.sigma2;
    F(i) = v.flags;
    Q(i) = v.found ? 1 : 0;
  }
  py::dict d;
  d["xyz"] = xyz;
  d["state"] = state;
  d["t"] = t;
  d["sigma2"] = sigma2;
  d["flags"] = flags;
  d["found"] = found;
  d["key"] = key;
  return d;
}

py::dict statsDict(const octotrav::client::Stats& s) {
  py::dict d;
  d["revision"] = s.revision;
  d["resolution"] = s.resolution;
  d["bounds_min"] = py::make_tuple(s.bounds_min.x, s.bounds_min.y, s.bounds_min.z);
  d["bounds_max"] = py::make_tuple(s.bounds_max.x, s.bounds_max.y, s.bounds_max.z);
  d["leaf_nodes"] = s.leaf_nodes;
  d["occupied_voxels"] = s.occupied_voxels;
  d["free_voxels"] = s.free_voxels;
  d["surface_voxels"] = s.surface_voxels;
  d["traversable"] = s.traversable;
  d["non_traversable"] = s.non_traversable;
  d["unknown_surface"] = s.unknown_surface;
  d["touched"] = s.touched;
  d["scans"] = s.scans;
  d["poses"] = s.poses;
  d["flipper_states"] = s.flipper_states;
  d["tactile_frames"] = s.tactile_frames;
  d["scan_rate_hz"] = s.scan_rate_hz;
  d["pose_rate_hz"] = s.pose_rate_hz;
  d["flipper_rate_hz"] = s.flipper_rate_hz;
  d["tactile_rate_hz"] = s.tactile_rate_hz;
  d["refused"] = s.refused;
  d["last_error"] = s.last_error;
  return d;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "Private compiled module of the octotrav package: use octotrav.Client.";

  static py::exception<octotrav::client::ServiceError> error(m, "Error");
  static py::exception<octotrav::client::TimeoutError> timeout(m, "Timeout", PyExc_TimeoutError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const octotrav::client::ServiceError& e) {
      py::object exc = py::reinterpret_borrow<py::object>(error.ptr())(e.what());
      exc.attr("status") = e.status();
      PyErr_SetObject(error.ptr(), exc.ptr());
    } catch (const octotrav::client::TimeoutError& e) {
      timeout(e.what());
    }
  });

  py::class_<Client>(m, "Client")
      .def(py::init([](std::optional<uint32_t> domain, double timeout_s) {
             ClientOptions o;
             o.domain = domain;
             o.timeout_s = timeout_s;
             return new Client(o);
           }),
           py::arg("domain") = py::none(), py::arg("timeout") = 5.0)
      .def("wait_for_server", &Client::waitForServer, py::arg("timeout"),
           py::call_guard<py::gil_scoped_release>())
      .def("query_points",
           [](Client& c, const py::array_t<double, py::array::c_style | py::array::forcecast>& a) {
             auto pts = toPoints(a, "query_points");
             std::vector<Voxel> out;
             {
               py::gil_scoped_release release;
               out = c.queryPoints(pts);
             }
             return voxelColumns(out);
           })
      .def("query_column",
           [](Client& c, double x, double y) {
             std::vector<Voxel> out;
             {
               py::gil_scoped_release release;
               out = c.queryColumn(x, y);
             }
             return voxelColumns(out);
           })
      .def("query_box",
           [](Client& c, std::array<double, 3> lo, std::array<double, 3> hi, uint32_t offset,
              uint32_t limit) {
             octotrav::client::BoxPage page;
             {
               py::gil_scoped_release release;
               page = c.queryBox({lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}, offset, limit);
             }
             py::dict d;
             d["voxels"] = voxelColumns(page.voxels);
             d["total"] = page.total;
             d["next_offset"] = page.next_offset;
             d["more"] = page.more;
             d["revision"] = page.revision;
             return d;
           })
      .def("path_cost",
           [](Client& c, const py::array_t<double, py::array::c_style | py::array::forcecast>& a) {
             auto pts = toPoints(a, "path_cost");
             octotrav::client::PathCost r;
             {
               py::gil_scoped_release release;
               r = c.pathCost(pts);
             }
             py::dict d;
             d["cost"] = r.cost;
             d["max_t"] = r.max_t;
             d["blocked"] = r.blocked;
             d["first_blocked"] =
                 py::make_tuple(r.first_blocked.x, r.first_blocked.y, r.first_blocked.z);
             d["touched_share"] = r.touched_share;
             d["length"] = r.length;
             d["samples"] = r.samples;
             d["revision"] = r.revision;
             return d;
           })
      .def(
          "grid2d",
          [](Client& c, double height, std::optional<std::array<double, 4>> bounds) {
            octotrav::client::Grid g;
            {
              py::gil_scoped_release release;
              g = c.grid2d(height, bounds);
            }
            py::array_t<int8_t> data(
                {static_cast<py::ssize_t>(g.rows), static_cast<py::ssize_t>(g.width)});
            std::copy(g.data.begin(), g.data.end(), data.mutable_data());
            py::dict d;
            d["data"] = data;
            d["origin"] = py::make_tuple(g.origin_x, g.origin_y, g.height);
            d["resolution"] = g.resolution;
            d["revision"] = g.revision;
            return d;
          },
          py::arg("height"), py::arg("bounds") = py::none())
      .def("save", &Client::save, py::arg("path") = std::string(),
           py::call_guard<py::gil_scoped_release>())
      .def("load", &Client::load, py::arg("path"), py::call_guard<py::gil_scoped_release>())
      .def("clear", &Client::clear, py::call_guard<py::gil_scoped_release>())
      .def("stats",
           [](Client& c) {
             octotrav::client::Stats s;
             {
               py::gil_scoped_release release;
               s = c.stats();
             }
             return statsDict(s);
           })
      .def("latest_status",
           [](Client& c, double timeout_s) -> py::object {
             std::optional<octotrav::client::Stats> s;
             {
               py::gil_scoped_release release;
               s = c.latestStatus(timeout_s);
             }
             if (!s) return py::none();
             return statsDict(*s);
           })
      .def("publish_scan",
           [](Client& c, const py::array_t<float, py::array::c_style | py::array::forcecast>& a,
              const std::vector<double>& pose, double stamp_s) {
             if (a.ndim() != 2 || a.shape(1) != 3) {
               throw py::value_error("publish_scan: expected an N x 3 array of points");
             }
             std::vector<float> xyz(a.data(), a.data() + a.size());
             const Pose p = toPose(pose, "publish_scan: sensor_pose");
             py::gil_scoped_release release;
             c.publishScan(xyz, p, stamp_s);
           })
      .def("publish_pose",
           [](Client& c, const std::vector<double>& pose, double stamp_s) {
             const Pose p = toPose(pose, "publish_pose");
             py::gil_scoped_release release;
             c.publishPose(p, stamp_s);
           })
      .def("publish_flippers",
           [](Client& c, std::array<double, 4> angles, double stamp_s) {
             py::gil_scoped_release release;
             c.publishFlippers(angles, stamp_s);
           })
      .def("publish_tactile",
           [](Client& c, const std::string& module_id,
              const py::array_t<float, py::array::c_style | py::array::forcecast>& a,
              double stamp_s) {
             if (a.ndim() != 2) throw py::value_error("publish_tactile: expected a 2D array");
             std::vector<float> raw(a.data(), a.data() + a.size());
             const auto rows = static_cast<uint16_t>(a.shape(0));
             const auto cols = static_cast<uint16_t>(a.shape(1));
             py::gil_scoped_release release;
             c.publishTactile(module_id, rows, cols, raw, stamp_s);
           })
      .def("next_update",
           [](Client& c, double timeout_s) -> py::object {
             std::optional<octotrav::client::MapUpdate> u;
             {
               py::gil_scoped_release release;
               u = c.nextUpdate(timeout_s);
             }
             if (!u) return py::none();
             py::dict d;
             d["revision"] = u->revision;
             d["resolution"] = u->resolution;
             d["voxels"] = voxelColumns(u->voxels);
             return d;
           })
      .def_property_readonly("guid", &Client::guid);
}
