#!/usr/bin/env python3
"""Writes generated (not observed) target history for the Andorra sample (seeded, repeatable).

There are no public GPS traces of lost or walking people in our data, so this script makes
plausible ones on the real OSM trails of samples/andorra/roads.gpkg, for the map builder's history
layers (a kernel density of past trajectories and of sightings, decayed towards as_of
2026-06-01T00:00:00Z). It writes two files into OUT:

- history-tracks.gpx: GPX 1.1, 16 hikers' walks (trk "walk 1" ... in time order, one trkseg each,
  lat/lon with 7 decimals and a UTC time per point). Each walk is a seeded random walk on the
  graph of road vertices shared between lines (snapped to 0.5 m): trails (path, footway, track,
  bridleway, steps) preferred, minor roads (unclassified, residential, living_street, pedestrian)
  to connect, no U-turn unless at a dead end, every vertex at least 200 m inside the box
  x 371000-389000, y 4698000-4716000 (EPSG:32631), 0.8-1.4 m/s for 45-180 minutes, most walks
  from one of six trailheads, vertices thinned to >= 20 m apart, times by distance at the walk's
  speed. Start days spread over 2024-06-01 ... 2026-05-30, more of them in summer.
- history-sightings.geojson: RFC 7946 FeatureCollection (WGS 84 lon/lat, 7 decimals) of 34-46
  points (38 with this seed) 0-120 m from a trail: four clusters along trails where several walks
  pass, plus scattered ones; properties time (UTC), confidence (0.30-1.00) and kind (sighting,
  incident).

UTM 31N is converted to WGS 84 by the inverse transverse Mercator in Krueger's series to n^6
(Karney 2011), pure Python, so the output does not depend on the PROJ version (it agrees with
gdaltransform -s_srs EPSG:32631 -t_srs EPSG:4326 to 1e-8 m, identical at 7 decimals). Needs
ogr2ogr (gdal-bin) to read the roads; the road vertices are used only as snapped to 0.5 m.

  python3 tools/andorra-history.py [OUT]   (default samples/andorra)
"""
import datetime
import json
import math
import os
import random
import subprocess
import sys

SEED = 20260601
ROADS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "samples", "andorra",
                     "roads.gpkg")
BOX = (371000.0, 4698000.0, 389000.0, 4716000.0)  # x_min, y_min, x_max, y_max, EPSG:32631 [m]
MARGIN_M = 200.0  # every track vertex at least this far inside the box
SNAP_M = 0.5
TRAILS = {"path", "footway", "track", "bridleway", "steps"}
MINOR = {"unclassified", "residential", "living_street", "pedestrian"}
MINOR_WEIGHT = 0.3  # a minor road is this much less likely than a trail at a junction
REVISIT_WEIGHT = 0.15  # an edge already walked k times is REVISIT_WEIGHT^k as likely
TRACKS = 16
TRAILHEADS = 6
FROM_TRAILHEAD = 0.6
MIN_COMPONENT_TRAIL_M = 5000.0  # walks start only in parts of the network with this much trail
SPEED_MPS = (0.8, 1.4)
DURATION_MIN = (45.0, 180.0)
THIN_M = 20.0
FIRST_DAY = datetime.date(2024, 6, 1)
LAST_DAY = datetime.date(2026, 5, 30)
AS_OF = datetime.datetime(2026, 6, 1, tzinfo=datetime.timezone.utc)
CLUSTERS = 4
CLUSTER_POINTS = (6, 9)
CLUSTER_RADIUS_M = 700.0
SCATTERED = 10
SIGHTING_OFFSET_M = 120.0
INCIDENT_SHARE = 0.2

# WGS 84 and UTM zone 31N.
A_M = 6378137.0
F = 1 / 298.257223563
K0 = 0.9996
FALSE_EASTING_M = 500000.0
LON0_DEG = 3.0


def _krueger():
    n = F / (2 - F)
    big_a = A_M / (1 + n) * (1 + n ** 2 / 4 + n ** 4 / 64 + n ** 6 / 256)
    beta = (
        n / 2 - 2 * n ** 2 / 3 + 37 * n ** 3 / 96 - n ** 4 / 360 - 81 * n ** 5 / 512
        + 96199 * n ** 6 / 604800,
        n ** 2 / 48 + n ** 3 / 15 - 437 * n ** 4 / 1440 + 46 * n ** 5 / 105
        - 1118711 * n ** 6 / 3870720,
        17 * n ** 3 / 480 - 37 * n ** 4 / 840 - 209 * n ** 5 / 4480 + 5569 * n ** 6 / 90720,
        4397 * n ** 4 / 161280 - 11 * n ** 5 / 504 - 830251 * n ** 6 / 7257600,
        4583 * n ** 5 / 161280 - 108847 * n ** 6 / 3991680,
        20648693 * n ** 6 / 638668800,
    )
    return big_a, beta, math.sqrt(F * (2 - F))


BIG_A, BETA, ECC = _krueger()


def utm31n_to_lat_lon(x, y):
    """(lat, lon) [deg] of UTM 31N (x, y) [m]: Krueger's series to n^6, then Newton for the
    geodetic latitude from the conformal one (Karney 2011, eqs. 7, 19, 11, 15, 36)."""
    xi = y / (K0 * BIG_A)
    eta = (x - FALSE_EASTING_M) / (K0 * BIG_A)
    xi1, eta1 = xi, eta
    for j, b in enumerate(BETA, start=1):
        xi1 -= b * math.sin(2 * j * xi) * math.cosh(2 * j * eta)
        eta1 -= b * math.cos(2 * j * xi) * math.sinh(2 * j * eta)
    tau1 = math.sin(xi1) / math.hypot(math.sinh(eta1), math.cos(xi1))  # conformal tan(lat)
    lon = LON0_DEG + math.degrees(math.atan2(math.sinh(eta1), math.cos(xi1)))
    e2 = ECC * ECC
    tau = tau1
    for _ in range(8):
        sigma = math.sinh(ECC * math.atanh(ECC * tau / math.hypot(1, tau)))
        tau1_of_tau = tau * math.hypot(1, sigma) - sigma * math.hypot(1, tau)
        step = ((tau1 - tau1_of_tau) / math.hypot(1, tau1_of_tau) * (1 + (1 - e2) * tau * tau)
                / ((1 - e2) * math.hypot(1, tau)))
        tau += step
        if abs(step) < 1e-15:
            break
    return math.degrees(math.atan(tau)), lon


def read_roads(path):
    """[(highway, [(x, y), ...]), ...] of every line part, vertices snapped to SNAP_M."""
    out = subprocess.run(["ogr2ogr", "-f", "GeoJSON", "/vsistdout/", path, "roads", "-select",
                          "highway", "-t_srs", "EPSG:32631"],
                         check=True, capture_output=True, text=True).stdout
    lines = []
    for feature in json.loads(out)["features"]:
        geometry = feature["geometry"]
        if geometry is None:
            continue
        parts = (geometry["coordinates"] if geometry["type"] == "MultiLineString"
                 else [geometry["coordinates"]])
        for part in parts:
            snapped = [(round(p[0] / SNAP_M) * SNAP_M, round(p[1] / SNAP_M) * SNAP_M) for p in part]
            lines.append((feature["properties"]["highway"] or "", snapped))
    lines.sort()
    return lines


def inside(p, margin):
    return (BOX[0] + margin <= p[0] <= BOX[2] - margin
            and BOX[1] + margin <= p[1] <= BOX[3] - margin)


class Network:
    """The walkable graph: nodes are snapped vertices at least MARGIN_M inside the box, edges the
    line segments between them, each marked trail or minor (trail wins where both run)."""

    def __init__(self, lines):
        self.adj = {}
        roads = set()  # vertices of roads a hiker does not walk on: where trailheads are
        for highway, pts in lines:
            if highway not in TRAILS and highway not in MINOR:
                roads.update(pts)
                continue
            trail = highway in TRAILS
            for a, b in zip(pts, pts[1:]):
                if a == b or not inside(a, MARGIN_M) or not inside(b, MARGIN_M):
                    continue
                for u, v in ((a, b), (b, a)):
                    edges = self.adj.setdefault(u, {})
                    edges[v] = edges.get(v, False) or trail
        self.nodes = sorted(self.adj)
        self.neighbours = {u: sorted(self.adj[u]) for u in self.nodes}
        self.trail_edges = sorted((u, v) for u in self.nodes for v in self.neighbours[u]
                                  if u < v and self.adj[u][v])
        component, trail_m = {}, []
        for start in self.nodes:
            if start in component:
                continue
            index, stack, length = len(trail_m), [start], 0.0
            component[start] = index
            while stack:
                u = stack.pop()
                for v in self.neighbours[u]:
                    if u < v and self.adj[u][v]:
                        length += math.dist(u, v)
                    if v not in component:
                        component[v] = index
                        stack.append(v)
            trail_m.append(length)
        self.walkable = [u for u in self.nodes
                         if trail_m[component[u]] >= MIN_COMPONENT_TRAIL_M
                         and any(self.adj[u].values())]
        self.trailheads = [u for u in self.walkable
                           if u in roads or not all(self.adj[u].values())]

    def walk(self, rng, start, length_m):
        """Vertices of a random walk of length_m [m] from start (the last one interpolated)."""
        path, previous, walked, done = [start], None, {}, 0.0
        while True:
            u = path[-1]
            choices = [v for v in self.neighbours[u] if v != previous] or [previous]
            weights = [(1.0 if self.adj[u][v] else MINOR_WEIGHT)
                       * REVISIT_WEIGHT ** walked.get((min(u, v), max(u, v)), 0)
                       for v in choices]
            v = rng.choices(choices, weights)[0]
            step = math.dist(u, v)
            if done + step >= length_m:
                t = (length_m - done) / step
                path.append((u[0] + t * (v[0] - u[0]), u[1] + t * (v[1] - u[1])))
                return path
            edge = (min(u, v), max(u, v))
            walked[edge] = walked.get(edge, 0) + 1
            path.append(v)
            previous, done = u, done + step


def thin(path):
    """(vertex, distance along the path [m]) at least THIN_M apart, first and last kept."""
    along, kept = 0.0, [(path[0], 0.0)]
    for a, b in zip(path, path[1:]):
        along += math.dist(a, b)
        if math.dist(kept[-1][0], b) >= THIN_M:
            kept.append((b, along))
    if kept[-1][0] != path[-1]:
        if len(kept) > 1 and math.dist(kept[-1][0], path[-1]) < THIN_M:
            kept.pop()
        kept.append((path[-1], along))
    return kept


def iso(t):
    return t.strftime("%Y-%m-%dT%H:%M:%SZ")


def random_day(rng, summer_bias):
    """A day of FIRST_DAY ... LAST_DAY, up to (1 + summer_bias) times likelier in mid-July."""
    days = (LAST_DAY - FIRST_DAY).days + 1
    while True:
        day = FIRST_DAY + datetime.timedelta(days=rng.randrange(days))
        season = 0.5 * (1 + math.cos(2 * math.pi * (day.timetuple().tm_yday - 196) / 365.25))
        if rng.random() * (1 + summer_bias) <= 1 + summer_bias * season:
            return day


def random_time(rng, first_hour, last_hour, summer_bias):
    day = random_day(rng, summer_bias)
    seconds = rng.randrange(int(first_hour * 3600), int(last_hour * 3600))
    return (datetime.datetime(day.year, day.month, day.day, tzinfo=datetime.timezone.utc)
            + datetime.timedelta(seconds=seconds))


def lat_lon_text(p):
    lat, lon = utm31n_to_lat_lon(*p)
    return f"{lat:.7f}", f"{lon:.7f}"


def make_tracks(rng, net):
    heads = []
    candidates = list(net.trailheads)
    rng.shuffle(candidates)
    for c in candidates:  # spread out: at least 3 km apart
        if all(math.dist(c, h) >= 3000.0 for h in heads):
            heads.append(c)
        if len(heads) == TRAILHEADS:
            break
    tracks = []
    for _ in range(TRACKS):
        start = (rng.choice(heads) if rng.random() < FROM_TRAILHEAD
                 else rng.choice(net.walkable))
        speed = round(rng.uniform(*SPEED_MPS), 2)
        minutes = rng.uniform(*DURATION_MIN)
        path = net.walk(rng, start, speed * minutes * 60)
        begin = random_time(rng, 6.5, 13.0, summer_bias=2.0)
        tracks.append((begin, speed, path))
    tracks.sort(key=lambda t: t[0])
    return tracks


def write_gpx(path, tracks):
    out = ['<?xml version="1.0" encoding="UTF-8"?>',
           '<gpx version="1.1" creator="deroa tools/andorra-history.py" '
           'xmlns="http://www.topografix.com/GPX/1/1">',
           "<metadata><name>Andorra hikers (generated)</name>"
           "<desc>Generated, not observed: seeded random walks of hikers on the OSM trails "
           "(tools/andorra-history.py)</desc>"
           '<copyright author="OpenStreetMap contributors"><license>'
           "https://opendatacommons.org/licenses/odbl/1-0/</license></copyright></metadata>"]
    points = 0
    for number, (begin, speed, vertices) in enumerate(tracks, start=1):
        kept = thin(vertices)
        minutes = kept[-1][1] / speed / 60
        out.append(f"<trk><name>walk {number}</name><desc>generated: {speed:.2f} m/s for "
                   f"{minutes:.0f} min, {kept[-1][1] / 1000:.1f} km</desc><trkseg>")
        for p, along in kept:
            lat, lon = lat_lon_text(p)
            t = begin + datetime.timedelta(seconds=round(along / speed))
            out.append(f'<trkpt lat="{lat}" lon="{lon}"><time>{iso(t)}</time></trkpt>')
        out.append("</trkseg></trk>")
        points += len(kept)
    out.append("</gpx>")
    with open(path, "w", encoding="utf-8", newline="\n") as f:
        f.write("\n".join(out) + "\n")
    return points


def point_near_trail(rng, edges):
    """A point 0-SIGHTING_OFFSET_M from a point drawn uniformly along the given trail edges."""
    a, b = rng.choices(edges, [math.dist(u, v) for u, v in edges])[0]
    t = rng.random()
    r = SIGHTING_OFFSET_M * rng.random() ** 1.5  # most close to the trail
    bearing = rng.uniform(0, 2 * math.pi)
    return (a[0] + t * (b[0] - a[0]) + r * math.sin(bearing),
            a[1] + t * (b[1] - a[1]) + r * math.cos(bearing))


def make_sightings(rng, net, tracks):
    # Cluster centres: trail vertices where the most walks pass, at least 2.5 km apart.
    passes = {}
    for number, (_, _, vertices) in enumerate(tracks):
        for v in sorted(set(vertices)):
            if v in net.adj and any(net.adj[v].values()):
                passes.setdefault(v, set()).add(number)
    tie = {v: rng.random() for v in sorted(passes)}
    ranked = sorted(passes, key=lambda v: (-len(passes[v]), tie[v]))
    centres = []
    for v in ranked:
        if all(math.dist(v, c) >= 2500.0 for c in centres):
            centres.append(v)
        if len(centres) == CLUSTERS:
            break
    draws = []
    for c in centres:
        near = [e for e in net.trail_edges if math.dist(e[0], c) <= CLUSTER_RADIUS_M]
        draws += [near] * rng.randint(*CLUSTER_POINTS)
    draws += [net.trail_edges] * SCATTERED
    sightings = []
    for edges in draws:
        while True:
            p = point_near_trail(rng, edges)
            if inside(p, 50.0):
                break
        incident = rng.random() < INCIDENT_SHARE
        confidence = rng.uniform(0.6, 1.0) if incident else rng.uniform(0.3, 0.9)
        time = random_time(rng, 6.0, 19.0, summer_bias=1.0)
        sightings.append((time, p, round(confidence, 2), "incident" if incident else "sighting"))
    sightings.sort(key=lambda s: s[0])
    return sightings, centres


def write_geojson(path, sightings):
    features = []
    for time, p, confidence, kind in sightings:
        lat, lon = lat_lon_text(p)
        features.append(f'{{"type": "Feature", "geometry": {{"type": "Point", "coordinates": '
                        f'[{lon}, {lat}]}}, "properties": {{"time": "{iso(time)}", '
                        f'"confidence": {confidence:.2f}, "kind": "{kind}"}}}}')
    with open(path, "w", encoding="utf-8", newline="\n") as f:
        f.write('{"type": "FeatureCollection", "features": [\n' + ",\n".join(features) + "\n]}\n")


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "samples/andorra"
    os.makedirs(out, exist_ok=True)
    rng = random.Random(SEED)
    net = Network(read_roads(ROADS))
    tracks = make_tracks(rng, net)
    for begin, speed, vertices in tracks:
        end = begin + datetime.timedelta(seconds=thin(vertices)[-1][1] / speed)
        if end >= AS_OF:
            sys.exit(f"andorra-history: a walk ends at {iso(end)}, not before as_of")
    points = write_gpx(os.path.join(out, "history-tracks.gpx"), tracks)
    sightings, centres = make_sightings(rng, net, tracks)
    write_geojson(os.path.join(out, "history-sightings.geojson"), sightings)
    print(f"andorra-history: {len(tracks)} walks ({points} points), {len(sightings)} sightings "
          f"around {len(centres)} hot spots in {out}")


if __name__ == "__main__":
    main()
