// Boost.Geometry and its rtree for the map geometry's .cpp files (headers keep Boost out of
// their users), included with GCC's maybe-uninitialized analysis silenced: its envelope
// code trips it (a false alarm). The rtree includes a header Boost 1.74 marks deprecated,
// which prints a note in every build; that note is turned off.
#pragma once

#ifndef BOOST_ALLOW_DEPRECATED_HEADERS
#define BOOST_ALLOW_DEPRECATED_HEADERS
#endif
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/index/rtree.hpp>
#pragma GCC diagnostic pop
