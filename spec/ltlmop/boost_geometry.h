// Boost.Geometry and its rtree for the map geometry's .cpp files (headers keep Boost out of
// their users), included with GCC's maybe-uninitialized analysis silenced: its envelope
// code trips it (a false alarm).
#pragma once

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/index/rtree.hpp>
#pragma GCC diagnostic pop
