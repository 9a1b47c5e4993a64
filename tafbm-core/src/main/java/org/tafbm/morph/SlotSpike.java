package org.tafbm.morph;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.List;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.LineString;
import org.locationtech.jts.geom.LinearRing;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.operation.distance.DistanceOp;
import org.locationtech.jts.operation.distance.IndexedFacetDistance;
import org.locationtech.jts.operation.overlayng.OverlayNG;
import org.locationtech.jts.operation.overlayng.OverlayNGRobust;
import org.tafbm.construction.RingPlan;

/**
 * A slot of a that b fills, closed across its width: a notch of a's ring that b's material covers (or an arm of a
 * ring that b's ring cuts off, such as an arm of a courtyard that b's courtyard does not have) much longer than
 * wide. The paper's construction shortens it along its length (its walls are heterogeneous and shrink), so its end
 * travels the slot's whole length while Hausdorff(a, b) sees only half its width. Here b's ring is given a
 * zero-width spike, out and back, from the middle of the slot's mouth P to the middle of its end wall T, and the
 * spike's corners are matched to the slot's (P to the mouth's corners, T to the end wall's first corner): the long
 * walls stay homogeneous sides, keep their directions and move towards each other while the end wall shrinks, so
 * the slot closes across its width. Near b (g &lt; {@link TafbmPlan#GATE}) the spike is cut away
 * ({@link RingPlan#atCut}: a cut without a hole), so b is reached exactly.
 *
 * <p>A slot is a part of the symmetric difference of the two rings' polygons bounded by one contiguous run of a's
 * vertices off b's ring and a mouth inside one side of b, with length |PT| &gt; {@value #ASPECT} × its mean width
 * (area / length) and a mouth narrower than {@value #ASPECT} mean widths (so a sliver along a whole side of b is
 * no slot), whose spike PT runs inside it. Stateless.
 */
final class SlotSpike {
    /** How much longer than wide a slot is, and at most how much wider its mouth is than its mean width. */
    static final double ASPECT = 2;

    private SlotSpike() {
    }

    /**
     * b's ring with the spikes of a's slots, the split points they force, and per spike its ring indices {P, T, T,
     * P'} (the two walls P→T and T→P').
     *
     * @param ring b's ring with the spikes (open, counter-clockwise)
     * @param forced per vertex of ring, the vertex of a its split point is given at, else −1
     */
    record Spiked(Coordinate[] ring, int[] forced, int[][] walls) {
        /** The cuts ({@link RingPlan#atCut}, without a hole) that drop the spikes from the plan's ring. */
        int[][] cuts(RingPlan plan) {
            int[][] cuts = new int[walls.length][];
            for (int k = 0; k < walls.length; k++) {
                int[] w = walls[k];
                cuts[k] = new int[] {plan.vertexOfB(w[0]), plan.vertexOfB(w[1]), plan.vertexOfB(w[2]),
                    plan.vertexOfB(w[3]), 1, 0, 0};
            }
            return cuts;
        }
    }

    /** One slot: where its spike leaves b's side {@code side} (P), its tip T, and a's vertices it is matched to. */
    private record Slot(int side, Coordinate p, Coordinate t, int mouthStart, int endWall, int mouthEnd) {
    }

    /**
     * The spikes of a's slots in b's ring, or null when a has none.
     *
     * @param a a's ring, open, counter-clockwise, cleaned
     * @param b b's ring, the same
     */
    static Spiked of(GeometryFactory f, Coordinate[] a, Coordinate[] b) {
        Polygon pa = f.createPolygon(closed(a));
        Polygon pb = f.createPolygon(closed(b));
        LinearRing ringB = pb.getExteriorRing();
        double tol = 1e-6 * Math.sqrt(pb.getArea());
        IndexedFacetDistance toB = new IndexedFacetDistance(ringB);
        boolean[] offB = new boolean[a.length];
        for (int i = 0; i < a.length; i++) {
            offB[i] = toB.distance(f.createPoint(a[i])) > tol;
        }
        List<Slot> slots = new ArrayList<>();
        for (Geometry d : new Geometry[] {OverlayNGRobust.overlay(pb, pa, OverlayNG.DIFFERENCE),
            OverlayNGRobust.overlay(pa, pb, OverlayNG.DIFFERENCE)}) {
            for (int k = 0; k < d.getNumGeometries(); k++) {
                Geometry c = d.getGeometryN(k);
                double diagonal = c.getEnvelopeInternal().getDiameter();
                // a slot's length is at most the diagonal and its area below length² / ASPECT: a cheap first test
                if (c instanceof Polygon part && part.getArea() > 0 && diagonal * diagonal > ASPECT * part.getArea()) {
                    Slot s = slot(f, part, a, b, ringB, offB, tol);
                    if (s != null) {
                        slots.add(s);
                    }
                }
            }
        }
        return slots.isEmpty() ? null : spiked(a, b, slots);
    }

    /** The slot this part of the symmetric difference is, or null. */
    private static Slot slot(GeometryFactory f, Polygon part, Coordinate[] a, Coordinate[] b, LinearRing ringB,
            boolean[] offB, double tol) {
        int n = a.length;
        boolean[] inner = new boolean[n];
        int count = 0;
        org.locationtech.jts.geom.Envelope near = new org.locationtech.jts.geom.Envelope(part.getEnvelopeInternal());
        near.expandBy(tol);
        for (int i = 0; i < n; i++) {
            inner[i] = offB[i] && near.contains(a[i]) && part.distance(f.createPoint(a[i])) < tol;
            count += inner[i] ? 1 : 0;
        }
        int first = runStart(inner);
        if (count < 2 || count > n - 2 || first < 0) {
            return null;
        }
        int last = (first + count - 1) % n;
        int m1 = (first - 1 + n) % n;
        int m2 = (last + 1) % n;
        Coordinate x1 = crossing(f, a[m1], a[first], ringB);
        Coordinate x2 = crossing(f, a[m2], a[last], ringB);
        Coordinate mid = new Coordinate((x1.x + x2.x) / 2, (x1.y + x2.y) / 2);
        int side = sideOf(b, mid);
        Coordinate p = project(b[side], b[(side + 1) % b.length], mid);
        if (p.distance(b[side]) <= tol || p.distance(b[(side + 1) % b.length]) <= tol) {
            return null; // at a corner of b: no side to run straight through once the spike is cut
        }
        // the end wall: the side between inner vertices whose middle lies deepest from the mouth
        int end = -1;
        double deepest = -1;
        for (int s = 0; s + 1 < count; s++) {
            int i = (first + s) % n;
            Coordinate c = new Coordinate((a[i].x + a[(i + 1) % n].x) / 2, (a[i].y + a[(i + 1) % n].y) / 2);
            if (c.distance(p) > deepest) {
                deepest = c.distance(p);
                end = i;
            }
        }
        Coordinate t = new Coordinate((a[end].x + a[(end + 1) % n].x) / 2, (a[end].y + a[(end + 1) % n].y) / 2);
        double length = p.distance(t);
        double width = part.getArea() / length;
        if (!(length > ASPECT * width) || !(length > ASPECT * x1.distance(x2))) {
            return null;
        }
        LineString spike = f.createLineString(new Coordinate[] {p, t});
        if (!part.buffer(tol).covers(spike)) {
            return null;
        }
        return new Slot(side, p, t, m1, end, m2);
    }

    /** The start of the one cyclic run of marked vertices, or −1 when they are not one run. */
    private static int runStart(boolean[] marked) {
        int n = marked.length;
        int starts = 0;
        int start = -1;
        for (int i = 0; i < n; i++) {
            if (marked[i] && !marked[(i - 1 + n) % n]) {
                starts++;
                start = i;
            }
        }
        return starts == 1 ? start : -1;
    }

    /** Where a's side from the mouth corner m (on or beyond b's ring) to the inner vertex i meets b's ring. */
    private static Coordinate crossing(GeometryFactory f, Coordinate m, Coordinate i, LinearRing ringB) {
        Geometry hit = f.createLineString(new Coordinate[] {m, i}).intersection(ringB);
        if (hit.isEmpty()) {
            return DistanceOp.nearestPoints(ringB, f.createPoint(m))[0];
        }
        Coordinate best = null;
        for (Coordinate c : hit.getCoordinates()) {
            if (best == null || c.distance(i) < best.distance(i)) {
                best = c;
            }
        }
        return best;
    }

    /** The side of the ring nearest the point. */
    private static int sideOf(Coordinate[] ring, Coordinate c) {
        int best = 0;
        double bestD = Double.POSITIVE_INFINITY;
        for (int i = 0; i < ring.length; i++) {
            double d = project(ring[i], ring[(i + 1) % ring.length], c).distance(c);
            if (d < bestD) {
                bestD = d;
                best = i;
            }
        }
        return best;
    }

    /** The point of segment s-e nearest c. */
    private static Coordinate project(Coordinate s, Coordinate e, Coordinate c) {
        double dx = e.x - s.x;
        double dy = e.y - s.y;
        double t = ((c.x - s.x) * dx + (c.y - s.y) * dy) / (dx * dx + dy * dy);
        t = Math.max(0, Math.min(1, t));
        return new Coordinate(s.x + t * dx, s.y + t * dy);
    }

    /** b's ring with each slot's P, T, P inserted into its side, in order along it. */
    private static Spiked spiked(Coordinate[] a, Coordinate[] b, List<Slot> slots) {
        List<Coordinate> out = new ArrayList<>();
        List<Integer> forced = new ArrayList<>();
        int[][] walls = new int[slots.size()][];
        for (int k = 0; k < b.length; k++) {
            out.add(b[k].copy());
            forced.add(-1);
            final int side = k;
            List<Integer> here = new ArrayList<>();
            for (int s = 0; s < slots.size(); s++) {
                if (slots.get(s).side() == side) {
                    here.add(s);
                }
            }
            here.sort(Comparator.comparingDouble(s -> b[side].distance(slots.get(s).p())));
            for (int s : here) {
                Slot slot = slots.get(s);
                int at = out.size();
                out.add(slot.p().copy());
                out.add(slot.t().copy());
                out.add(slot.p().copy());
                forced.addAll(List.of(slot.mouthStart(), slot.endWall(), slot.mouthEnd()));
                walls[s] = new int[] {at, at + 1, at + 1, at + 2};
            }
        }
        int[] f = forced.stream().mapToInt(Integer::intValue).toArray();
        return new Spiked(out.toArray(new Coordinate[0]), f, walls);
    }

    private static Coordinate[] closed(Coordinate[] open) {
        Coordinate[] c = Arrays.copyOf(open, open.length + 1);
        c[open.length] = open[0];
        return c;
    }
}
