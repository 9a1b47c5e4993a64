package org.tafbm.morph;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import org.locationtech.jts.algorithm.Distance;
import org.locationtech.jts.algorithm.Orientation;
import org.locationtech.jts.algorithm.PointLocation;
import org.locationtech.jts.algorithm.RayCrossingCounter;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.LineString;
import org.locationtech.jts.geom.Location;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.operation.overlayng.OverlayNG;
import org.locationtech.jts.operation.overlayng.OverlayNGRobust;

/**
 * A courtyard that is a hole at one end and a notch open to the outside at the other, given the same topology at
 * both ends: the hole is joined to its shell by a zero-width slit at the place of the other end's notch mouth, so
 * shell and hole become one weakly simple ring (shell to P, P to Q, round the hole from Q, Q to P, on along the
 * shell) that TAFBM morphs into the notched shell like any other ring. The slit's two sides are matched to the
 * notch's corridor walls; as g goes to the end with the hole, the mouth's width goes to zero and the courtyard
 * keeps its own sides.
 *
 * <p>The slit is a straight segment PQ from a point Q inside a side of the hole, along that side's normal into
 * the material (or from a corner of the hole straight on along one of its sides), to the first ring it meets,
 * which must be the shell (P); it must run outside the other end's material (through its corridor), and of the
 * candidates (Q at the middle of each hole side, at the feet of the other end's vertices on it, and half-way
 * between neighbouring feet) the one farthest from the other end's material is taken, then the shortest: the slit
 * runs down the middle of the corridor. Where no straight slit fits (the corridor bends), the slit has one
 * right-angled bend R: from Q (the middle of a hole side, or a corner) along the normal (or the side) to R, before
 * any ring and before the other end's material, then turned left or right to the shell, both segments outside
 * that material; R is tried at the feet on QR of the other end's vertices and half-way between them, and the
 * same order picks the slit. A hole qualifies when at least half of it lies outside the other end's shell (a
 * notch there, not material: {@link #OPEN}). A hole with no such slit (no notch at the other end, or a corridor
 * that needs more than one bend) stays a one-sided hole that grows or vanishes
 * ({@link OneSidedHole}). Stateless.
 */
final class CourtyardSlit {
    /** The share of a hole that must lie outside the other end's shell for it to be a courtyard open there. */
    static final double OPEN = 0.5;
    /** Clearance samples along a candidate slit. */
    private static final int SAMPLES = 16;
    private static final Coordinate[] NO_BENDS = new Coordinate[0];

    private CourtyardSlit() {
    }

    /**
     * One slit: hole {@code hole} of its polygon is reached from P, which lies inside side {@code shellSide} of the
     * shell (from vertex shellSide to shellSide + 1 of the open, counter-clockwise shell), at Q inside side
     * {@code holeSide} of the hole (of its open, counter-clockwise ring), straight or through the bends (from P's
     * end to Q's; not to be changed, the record shares the array).
     */
    record Slit(int hole, int shellSide, Coordinate p, int holeSide, Coordinate q, boolean atVertex, double clearance,
            Coordinate[] bends) {
        double along(Coordinate[] shell) {
            return shell[shellSide].distance(p);
        }

        /** P, the bends, Q. */
        Coordinate[] path() {
            Coordinate[] c = new Coordinate[bends.length + 2];
            c[0] = p;
            System.arraycopy(bends, 0, c, 1, bends.length);
            c[c.length - 1] = q;
            return c;
        }
    }

    /**
     * The slit of a hole, or null when the hole is not a courtyard open at the other end or no slit fits.
     *
     * @param shell the polygon's shell, open and counter-clockwise (cleaned)
     * @param holes the polygon's holes, each open and counter-clockwise (cleaned)
     * @param hole which hole
     * @param other the polygon at the other end
     */
    static Slit find(GeometryFactory f, Coordinate[] shell, List<Coordinate[]> holes, int hole, Polygon other) {
        Coordinate[] h = holes.get(hole);
        Polygon hp = f.createPolygon(closed(h));
        Polygon otherShell = f.createPolygon(other.getExteriorRing().getCoordinates());
        Coordinate[] ring = other.getExteriorRing().getCoordinates();
        if (!ringsMeet(h, ring) && RayCrossingCounter.locatePointInRing(h[0], ring) == Location.INTERIOR) {
            return null; // wholly inside the other end's shell: nothing of it outside, no overlay needed
        }
        if (!open(hp, otherShell)) {
            return null;
        }
        Slit straight = search(f, shell, holes, hole, hp, other, false);
        return straight != null ? straight : search(f, shell, holes, hole, hp, other, true);
    }

    /**
     * Whether at least {@link #OPEN} of the hole lies outside the other end's shell, as the overlay's difference area
     * says; decided without it where {@link ClipArea}'s estimate of the part inside is far enough from the line.
     */
    static boolean open(Polygon hp, Polygon otherShell) {
        double least = OPEN * hp.getArea();
        Coordinate[] h = hp.getExteriorRing().getCoordinates();
        Coordinate[] s = otherShell.getExteriorRing().getCoordinates();
        boolean convex = ClipArea.isConvex(h);
        double[] inside = convex || h.length <= s.length ? ClipArea.overlap(s, h, convex)
                : ClipArea.overlap(h, s, false);
        double bound = inside[1] + ClipArea.overlayBound(hp, otherShell) + 1e-12 * hp.getArea();
        double outside = hp.getArea() - inside[0];
        if (outside - bound >= least) {
            return true;
        }
        if (outside + bound < least) {
            return false;
        }
        return OverlayNGRobust.overlay(hp, otherShell, OverlayNG.DIFFERENCE).getArea() >= least;
    }

    /** The best slit of the hole: straight ones, or (bent) ones of two segments at a right angle. */
    private static Slit search(GeometryFactory f, Coordinate[] shell, List<Coordinate[]> holes, int hole,
            Polygon hp, Polygon other, boolean bent) {
        Coordinate[] h = holes.get(hole);
        Best best = new Best(f, other.getBoundary());
        for (int i = 0; i < h.length; i++) {
            Coordinate s = h[i];
            Coordinate e = h[(i + 1) % h.length];
            double len = s.distance(e);
            // outward normal of a counter-clockwise hole ring: away from the hole, into the material
            double nx = (e.y - s.y) / len;
            double ny = -(e.x - s.x) / len;
            List<Candidate> candidates = new ArrayList<>();
            // a bent slit is tried from fewer places: each one has many bends to try
            for (double t : bent ? new double[] {0.5} : feet(s, e, other)) {
                candidates.add(new Candidate(new Coordinate(s.x + t * (e.x - s.x), s.y + t * (e.y - s.y)), false,
                        nx, ny));
            }
            // from either end of the side straight on along it: the slit continues a side of the hole
            double ux = (e.x - s.x) / len;
            double uy = (e.y - s.y) / len;
            candidates.add(new Candidate(s.copy(), true, -ux, -uy));
            candidates.add(new Candidate(e.copy(), true, ux, uy));
            for (Candidate cand : candidates) {
                int rank = cand.vertex() ? 2 : 0;
                if (bent) {
                    for (Slit c : bentCandidates(f, shell, holes, hole, i, cand, hp, other)) {
                        best.offer(c, rank, s, e);
                    }
                } else {
                    best.offer(candidate(f, shell, holes, hole, i, cand, hp, other), rank, s, e);
                }
            }
        }
        return best.slit;
    }

    /**
     * The best slit so far: from a vertex first, then inside a side at least the corridor's clearance from its
     * ends, then the farthest from the other end's material (the slit runs down the middle of the corridor), then
     * the shortest.
     */
    private static final class Best {
        private final GeometryFactory f;
        private final Geometry otherBoundary;
        private Slit slit;
        private double clearance;
        private double length = Double.POSITIVE_INFINITY;
        private int rank = -1;

        Best(GeometryFactory f, Geometry otherBoundary) {
            this.f = f;
            this.otherBoundary = otherBoundary;
        }

        void offer(Slit c, int vertexRank, Coordinate s, Coordinate e) {
            if (c == null || vertexRank == 0 && rank == 2) {
                return; // null, or ranked 1 at most against a slit from a vertex: no need for its clearance
            }
            Coordinate[] path = c.path();
            double cl = Double.POSITIVE_INFINITY;
            double len = 0;
            for (int k = 0; k + 1 < path.length; k++) {
                cl = Math.min(cl, CourtyardSlit.clearance(f, path[k], path[k + 1], otherBoundary));
                len += path[k].distance(path[k + 1]);
            }
            int r = vertexRank > 0 ? vertexRank : Math.min(c.q().distance(s), c.q().distance(e)) >= cl ? 1 : 0;
            if (slit == null || r > rank || r == rank
                    && (cl > clearance * (1 + 1e-9) || cl >= clearance * (1 - 1e-9) && len < length)) {
                slit = new Slit(c.hole(), c.shellSide(), c.p(), c.holeSide(), c.q(), c.atVertex(), cl, c.bends);
                clearance = cl;
                length = len;
                rank = r;
            }
        }
    }

    /**
     * A place on the hole a slit may leave from, and its direction: inside a side along its normal, or at a vertex
     * straight on along one of its sides. Ranked: 2 from a vertex (the joined ring gets no new corner there), 1 inside
     * a side at least the corridor's clearance from its ends, 0 otherwise (a slit next to a corner folds there).
     */
    private record Candidate(Coordinate q, boolean vertex, double nx, double ny) {
    }

    /**
     * The slit from the candidate along n, or null: it must reach the shell first, leave the hole outwards and run
     * outside the other end's material.
     */
    private static Slit candidate(GeometryFactory f, Coordinate[] shell, List<Coordinate[]> holes, int hole,
            int side, Candidate cand, Polygon holePolygon, Polygon other) {
        double nx = cand.nx();
        double ny = cand.ny();
        int n = holes.get(hole).length;
        int atVertex = -1;
        if (cand.vertex()) {
            atVertex = cand.q().equals2D(holes.get(hole)[side]) ? side : (side + 1) % n;
            if (!leavesHole(f, cand, holePolygon)) {
                return null; // a reflex corner: the ray runs into the hole
            }
        }
        Slit c = cast(shell, holes, hole, side, atVertex, cand.q(), nx, ny);
        if (c == null || crossesMaterial(f, c.q(), c.p(), other)) {
            return null; // the slit would cross the other end's material: not its corridor
        }
        return c;
    }

    private static boolean crossesMaterial(GeometryFactory f, Coordinate from, Coordinate to, Polygon other) {
        // where the segment meets no side of other, it lies wholly inside or wholly outside: no overlay needed
        Envelope env = new Envelope(from, to);
        if (!env.intersects(other.getEnvelopeInternal())) {
            return false;
        }
        if (!from.equals2D(to)) {
            double[] ts = crossings(from, to, env, other);
            if (ts.length == 0) {
                return PointLocation.isInRing(from, other.getExteriorRing().getCoordinates())
                        && !inAnyHole(from, other);
            }
            if (clearlyInside(from, to, ts, other)) {
                return true; // a stretch of at least 1e-6 of it runs inside: far above the overlay's 1e-9
            }
        }
        LineString seg = f.createLineString(new Coordinate[] {from, to});
        return OverlayNGRobust.overlay(seg, other, OverlayNG.INTERSECTION).getLength() > 1e-9 * seg.getLength();
    }

    /**
     * Where the segment from→to touches or crosses a side of any ring of the polygon, as sorted parameters along it
     * (approximate: the stretches between them are what counts); empty when it meets none (decided exactly, with
     * JTS's robust orientation predicate).
     */
    private static double[] crossings(Coordinate from, Coordinate to, Envelope env, Polygon other) {
        double dx = to.x - from.x;
        double dy = to.y - from.y;
        double l2 = dx * dx + dy * dy;
        double[] ts = new double[8];
        int n = 0;
        for (int r = 0; r <= other.getNumInteriorRing(); r++) {
            Coordinate[] c = (r == 0 ? other.getExteriorRing() : other.getInteriorRingN(r - 1)).getCoordinates();
            for (int i = 0; i + 1 < c.length; i++) {
                Coordinate p0 = c[i];
                Coordinate p1 = c[i + 1];
                if (!env.intersects(p0, p1)) {
                    continue;
                }
                if (!meets(from, to, p0, p1)) {
                    continue;
                }
                boolean collinear = Orientation.index(from, to, p0) == 0 && Orientation.index(from, to, p1) == 0;
                if (n + 2 > ts.length) {
                    ts = java.util.Arrays.copyOf(ts, 2 * ts.length);
                }
                if (collinear) { // the overlap's ends: the side's ends, clamped to the segment
                    ts[n++] = ((p0.x - from.x) * dx + (p0.y - from.y) * dy) / l2;
                    ts[n++] = ((p1.x - from.x) * dx + (p1.y - from.y) * dy) / l2;
                } else {
                    double ex = p1.x - p0.x;
                    double ey = p1.y - p0.y;
                    double den = dx * ey - dy * ex;
                    ts[n++] = den == 0 ? 0 : ((p0.x - from.x) * ey - (p0.y - from.y) * ex) / den;
                }
            }
        }
        // a handful of crossings: sorted in place by insertion, in Double.compare's order as Arrays.sort sorts
        for (int i = 1; i < n; i++) {
            double t = ts[i];
            int j = i - 1;
            while (j >= 0 && Double.compare(ts[j], t) > 0) {
                ts[j + 1] = ts[j];
                j--;
            }
            ts[j + 1] = t;
        }
        return n == ts.length ? ts : java.util.Arrays.copyOf(ts, n);
    }

    /** Whether the segments ab and pq touch or cross (JTS's robust orientation predicate). */
    private static boolean meets(Coordinate a, Coordinate b, Coordinate p, Coordinate q) {
        int o1 = Orientation.index(a, b, p);
        int o2 = Orientation.index(a, b, q);
        if (o1 * o2 > 0) {
            return false; // pq strictly on one side of ab's line: no point of pq on ab (the tests below all fail)
        }
        int o3 = Orientation.index(p, q, a);
        int o4 = Orientation.index(p, q, b);
        return o1 * o2 < 0 && o3 * o4 < 0 || o1 == 0 && within(a, b, p) || o2 == 0 && within(a, b, q)
                || o3 == 0 && within(p, q, a) || o4 == 0 && within(p, q, b);
    }

    /** Whether an open ring and a closed one touch or cross anywhere. */
    private static boolean ringsMeet(Coordinate[] open, Coordinate[] closed) {
        for (int i = 0; i < open.length; i++) {
            Coordinate a = open[i];
            Coordinate b = open[(i + 1) % open.length];
            Envelope env = new Envelope(a, b);
            for (int j = 0; j + 1 < closed.length; j++) {
                if (env.intersects(closed[j], closed[j + 1]) && meets(a, b, closed[j], closed[j + 1])) {
                    return true;
                }
            }
        }
        return false;
    }

    /** Whether c, collinear with a and b, lies on the segment ab. */
    private static boolean within(Coordinate a, Coordinate b, Coordinate c) {
        return Math.min(a.x, b.x) <= c.x && c.x <= Math.max(a.x, b.x) && Math.min(a.y, b.y) <= c.y
                && c.y <= Math.max(a.y, b.y);
    }

    /**
     * Whether a stretch of the segment between two neighbouring crossings (or an end), at least 1e-6 of its length,
     * has its middle strictly inside the polygon: then all of that stretch is (it meets no ring in between).
     */
    private static boolean clearlyInside(Coordinate from, Coordinate to, double[] ts, Polygon other) {
        double prev = 0;
        for (int k = 0; k <= ts.length; k++) {
            double t = k < ts.length ? Math.min(1, Math.max(0, ts[k])) : 1;
            if (t - prev >= 1e-6) {
                double m = (prev + t) / 2;
                Coordinate c = new Coordinate(from.x + m * (to.x - from.x), from.y + m * (to.y - from.y));
                if (strictlyInside(c, other)) {
                    return true;
                }
            }
            prev = Math.max(prev, t);
        }
        return false;
    }

    private static boolean strictlyInside(Coordinate c, Polygon p) {
        if (RayCrossingCounter.locatePointInRing(c, p.getExteriorRing().getCoordinates()) != Location.INTERIOR) {
            return false;
        }
        for (int r = 0; r < p.getNumInteriorRing(); r++) {
            if (RayCrossingCounter.locatePointInRing(c, p.getInteriorRingN(r).getCoordinates())
                    != Location.EXTERIOR) {
                return false;
            }
        }
        return true;
    }

    private static boolean inAnyHole(Coordinate c, Polygon p) {
        for (int r = 0; r < p.getNumInteriorRing(); r++) {
            if (PointLocation.isInRing(c, p.getInteriorRingN(r).getCoordinates())) {
                return true;
            }
        }
        return false;
    }

    /** Whether a vertex candidate leaves its hole outwards (not at a reflex corner, into the hole). */
    private static boolean leavesHole(GeometryFactory f, Candidate cand, Polygon holePolygon) {
        double eps = 1e-6 * Math.sqrt(holePolygon.getArea());
        Coordinate step = new Coordinate(cand.q().x + eps * cand.nx(), cand.q().y + eps * cand.ny());
        // in or on the ring: what covers() decides for a polygon without holes, without building a point
        return !PointLocation.isInRing(step, holePolygon.getExteriorRing().getCoordinates());
    }

    /**
     * The slits of two segments at a right angle from the candidate: along n to a bend R before the first ring
     * and before the other end's material, then turned left or right to the shell, outside that material. The
     * bends tried are the feet on the first segment of the other end's vertices and the points half-way between
     * them (the middle of a corridor whose walls run across the first segment).
     */
    private static List<Slit> bentCandidates(GeometryFactory f, Coordinate[] shell, List<Coordinate[]> holes,
            int hole, int side, Candidate cand, Polygon holePolygon, Polygon other) {
        List<Slit> out = new ArrayList<>();
        int n = holes.get(hole).length;
        int atVertex = -1;
        if (cand.vertex()) {
            atVertex = cand.q().equals2D(holes.get(hole)[side]) ? side : (side + 1) % n;
            if (!leavesHole(f, cand, holePolygon)) {
                return out;
            }
        }
        Coordinate q = cand.q();
        double nx = cand.nx();
        double ny = cand.ny();
        double[] hit = {Double.POSITIVE_INFINITY, -1};
        nearest(shell, q, nx, ny, -1, -1, hit);
        for (int k = 0; k < holes.size(); k++) {
            int skip = k != hole ? -1 : atVertex < 0 ? side : atVertex;
            int skip2 = k != hole || atVertex < 0 ? -1 : (atVertex - 1 + n) % n;
            nearest(holes.get(k), q, nx, ny, skip, skip2, hit);
        }
        for (int r = 0; r <= other.getNumInteriorRing(); r++) {
            Coordinate[] c = (r == 0 ? other.getExteriorRing() : other.getInteriorRingN(r - 1)).getCoordinates();
            nearest(java.util.Arrays.copyOf(c, c.length - 1), q, nx, ny, -1, -1, hit);
        }
        double reach = hit[0];
        if (!Double.isFinite(reach)) {
            return out;
        }
        for (double t : bendsAlong(q, nx, ny, reach, other)) {
            Coordinate bend = new Coordinate(q.x + t * nx, q.y + t * ny);
            if (crossesMaterial(f, q, bend, other)) {
                continue; // the first segment is the same for both turns
            }
            for (int turn = -1; turn <= 1; turn += 2) {
                Slit c = cast(shell, holes, -1, -1, -1, bend, -turn * ny, turn * nx);
                if (c == null || crossesMaterial(f, bend, c.p(), other)) {
                    continue;
                }
                out.add(new Slit(hole, c.shellSide(), c.p(), atVertex < 0 ? side : atVertex, q.copy(),
                        atVertex >= 0, 0, new Coordinate[] {bend}));
            }
        }
        return out;
    }

    /** Distances in (0, reach) along q + t·n: the feet of the other end's vertices and the points between. */
    private static double[] bendsAlong(Coordinate q, double nx, double ny, double reach, Polygon other) {
        List<Double> ts = new ArrayList<>();
        ts.add(0.0);
        ts.add(reach);
        double tol = 1e-6 * reach;
        for (Coordinate v : other.getCoordinates()) {
            double t = (v.x - q.x) * nx + (v.y - q.y) * ny;
            if (t > tol && t < reach - tol) {
                ts.add(t);
            }
        }
        ts.sort(Comparator.naturalOrder());
        List<Double> out = new ArrayList<>();
        for (int k = 0; k + 1 < ts.size(); k++) {
            if (k > 0) {
                out.add(ts.get(k));
            }
            if (ts.get(k + 1) - ts.get(k) > tol) {
                out.add((ts.get(k) + ts.get(k + 1)) / 2);
            }
        }
        return out.stream().mapToDouble(Double::doubleValue).toArray();
    }

    /** Parameters in (0, 1) on the side s-e: its middle, the feet of the other end's vertices, and between them. */
    private static double[] feet(Coordinate s, Coordinate e, Polygon other) {
        double dx = e.x - s.x;
        double dy = e.y - s.y;
        double l2 = dx * dx + dy * dy;
        List<Double> ts = new ArrayList<>();
        for (int r = 0; r <= other.getNumInteriorRing(); r++) {
            Coordinate[] c = (r == 0 ? other.getExteriorRing() : other.getInteriorRingN(r - 1)).getCoordinates();
            for (Coordinate v : c) {
                double t = ((v.x - s.x) * dx + (v.y - s.y) * dy) / l2;
                if (t > 1e-6 && t < 1 - 1e-6) {
                    ts.add(t);
                }
            }
        }
        ts.sort(Comparator.naturalOrder());
        List<Double> out = new ArrayList<>();
        out.add(0.5);
        for (int k = 0; k < ts.size(); k++) {
            out.add(ts.get(k));
            if (k + 1 < ts.size()) {
                out.add((ts.get(k) + ts.get(k + 1)) / 2);
            }
        }
        return out.stream().mapToDouble(Double::doubleValue).toArray();
    }

    /**
     * The ray from q along n to the first ring side it meets: a slit when that is a side of the shell (and not at a
     * shell vertex), else null.
     */
    private static Slit cast(Coordinate[] shell, List<Coordinate[]> holes, int hole, int holeSide, int atVertex,
            Coordinate q, double nx, double ny) {
        double[] hit = {Double.POSITIVE_INFINITY, -1};
        nearest(shell, q, nx, ny, -1, -1, hit);
        double shellHit = hit[0];
        int side = (int) hit[1];
        int n = hole < 0 ? 0 : holes.get(hole).length;
        for (int k = 0; k < holes.size(); k++) {
            // the ray starts on its own side (and, from a vertex, on the side before it too); from a bend, on none
            int skip2 = atVertex < 0 ? -1 : (atVertex - 1 + n) % n;
            nearest(holes.get(k), q, nx, ny, k == hole ? (atVertex < 0 ? holeSide : atVertex) : -1,
                    k == hole ? skip2 : -1, hit);
        }
        if (side < 0 || hit[0] < shellHit || !Double.isFinite(shellHit)) {
            return null;
        }
        Coordinate p = new Coordinate(q.x + shellHit * nx, q.y + shellHit * ny);
        Coordinate s = shell[side];
        Coordinate e = shell[(side + 1) % shell.length];
        double tol = 1e-6 * s.distance(e);
        if (p.distance(s) <= tol || p.distance(e) <= tol) {
            return null; // at a shell corner: the slit's sides would meet the shell's at a fold
        }
        return atVertex < 0 ? new Slit(hole, side, p, holeSide, q, false, 0, NO_BENDS)
                : new Slit(hole, side, p, atVertex, q, true, 0, NO_BENDS);
    }

    /** Lowers hit {distance, side} to the nearest side of the ring the ray q + s·n (s &gt; 0) crosses. */
    private static void nearest(Coordinate[] ring, Coordinate q, double nx, double ny, int skip, int skip2,
            double[] hit) {
        for (int i = 0; i < ring.length; i++) {
            if (i == skip || i == skip2) {
                continue;
            }
            Coordinate a = ring[i];
            Coordinate b = ring[(i + 1) % ring.length];
            double ex = b.x - a.x;
            double ey = b.y - a.y;
            double den = nx * ey - ny * ex;
            if (den == 0) {
                continue;
            }
            double wx = a.x - q.x;
            double wy = a.y - q.y;
            double s = (wx * ey - wy * ex) / den;
            double u = (wx * ny - wy * nx) / den;
            if (s > 0 && u >= 0 && u <= 1 && s < hit[0]) {
                hit[0] = s;
                hit[1] = i;
            }
        }
    }

    /**
     * The least distance from the slit's inner points to the other end's boundary: the least point-segment
     * distance over the boundary's sides, the value {@code boundary.distance(point)} gives, without its allocation.
     */
    private static double clearance(GeometryFactory f, Coordinate q, Coordinate p, Geometry boundary) {
        double least = Double.POSITIVE_INFINITY;
        for (int k = 1; k < SAMPLES; k++) {
            double t = k / (double) SAMPLES;
            Coordinate c = new Coordinate(q.x + t * (p.x - q.x), q.y + t * (p.y - q.y));
            for (int r = 0; r < boundary.getNumGeometries(); r++) {
                Coordinate[] line = boundary.getGeometryN(r).getCoordinates();
                for (int i = 0; i + 1 < line.length; i++) {
                    Coordinate a = line[i];
                    Coordinate b = line[i + 1];
                    // the side's box is farther than the least so far (with room for rounding): so is the side
                    double ex = Math.max(0, Math.max(Math.min(a.x, b.x) - c.x, c.x - Math.max(a.x, b.x)));
                    double ey = Math.max(0, Math.max(Math.min(a.y, b.y) - c.y, c.y - Math.max(a.y, b.y)));
                    if (!(ex * ex + ey * ey > least * least * (1 + 1e-9))) {
                        least = Math.min(least, Distance.pointToSegment(c, a, b));
                    }
                }
            }
        }
        return least;
    }

    /**
     * The shell with each slit's hole joined in: open, counter-clockwise (material on the left), weakly simple.
     * Fills {@code wallSides} with, per slit in the order given, the ring indices {P, Q, Q, P} of its two walls: from
     * P (through the bends) to Q, and from Q back to P.
     */
    static Coordinate[] join(Coordinate[] shell, List<Coordinate[]> holes, List<Slit> slits, int[][] wallSides) {
        List<Coordinate> out = new ArrayList<>();
        for (int k = 0; k < shell.length; k++) {
            out.add(shell[k].copy());
            final int side = k;
            List<Integer> here = new ArrayList<>();
            for (int s = 0; s < slits.size(); s++) {
                if (slits.get(s).shellSide() == side) {
                    here.add(s);
                }
            }
            here.sort(Comparator.comparingDouble(s -> slits.get(s).along(shell)));
            for (int s : here) {
                Slit slit = slits.get(s);
                Coordinate[] h = holes.get(slit.hole());
                int n = h.length;
                out.add(slit.p().copy());
                int first = out.size() - 1;
                for (Coordinate c : slit.bends()) {
                    out.add(c.copy());
                }
                int q = out.size();
                out.add(slit.q().copy());
                // round the hole clockwise from Q: the hole's vertices backwards from the start of Q's side
                // (from a vertex, Q is that vertex and the walk starts at the one before it)
                for (int j = slit.atVertex() ? 1 : 0; j < n; j++) {
                    out.add(h[((slit.holeSide() - j) % n + n) % n].copy());
                }
                out.add(slit.q().copy());
                int back = out.size() - 1;
                for (int j = slit.bends().length - 1; j >= 0; j--) {
                    out.add(slit.bends()[j].copy());
                }
                out.add(slit.p().copy());
                wallSides[s] = new int[] {first, q, back, out.size() - 1};
            }
        }
        return out.toArray(new Coordinate[0]);
    }

    /**
     * The vertices of the other end's ring that the slit's four corners are matched to: {P's on the left of P→Q,
     * Q's on the left, Q's on the right, P's on the right}: the nearest vertex to each corner on that side of the
     * slit's line there (its first segment's at P, its last's at Q: the corridor's walls run either side of it).
     */
    static int[] corners(Slit s, Coordinate[] other) {
        Coordinate[] path = s.path();
        Coordinate p1 = path[1];
        Coordinate q0 = path[path.length - 2];
        double px = p1.x - s.p().x;
        double py = p1.y - s.p().y;
        double qx = s.q().x - q0.x;
        double qy = s.q().y - q0.y;
        return new int[] {nearestVertex(other, s.p(), s.p(), px, py, 1), nearestVertex(other, s.q(), q0, qx, qy, 1),
            nearestVertex(other, s.q(), q0, qx, qy, -1), nearestVertex(other, s.p(), s.p(), px, py, -1)};
    }

    /** The vertex nearest c on the given side (1 left, −1 right) of the line through o along (dx, dy). */
    private static int nearestVertex(Coordinate[] ring, Coordinate c, Coordinate o, double dx, double dy, int side) {
        int best = 0;
        double bestD = Double.POSITIVE_INFINITY;
        for (int i = 0; i < ring.length; i++) {
            double cross = dx * (ring[i].y - o.y) - dy * (ring[i].x - o.x);
            double d = ring[i].distance(c);
            if (cross * side > 0 && d < bestD) {
                bestD = d;
                best = i;
            }
        }
        return best;
    }

    private static Coordinate[] closed(Coordinate[] open) {
        Coordinate[] c = new Coordinate[open.length + 1];
        for (int i = 0; i < open.length; i++) {
            c[i] = open[i].copy();
        }
        c[open.length] = open[0].copy();
        return c;
    }
}
