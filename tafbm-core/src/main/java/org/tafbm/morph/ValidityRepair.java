package org.tafbm.morph;

import java.util.ArrayList;
import java.util.List;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.LinearRing;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.operation.valid.IsValidOp;
import org.tafbm.construction.RingPlan;
import org.tafbm.construction.RingSet;
import org.tafbm.construction.Validity;

/**
 * Everything the morphs of this package do where the construction is not valid, in one place, with its settings:
 * <ol>
 *   <li><b>Rematching</b> (plan time, TAFBM): when the shell's construction is not simple at one of the
 *       {@link #PROBES}, the shell is matched again with smaller radii ({@link #RADIUS_FACTORS}), in the other
 *       frame, and with other angle tolerances ({@link #angleTolerances}); the first candidate whose probes are all
 *       simple is kept, else the first candidate.</li>
 *   <li><b>Hole fitting</b> (evaluation): a hole that crosses the shell or another hole, or is not simple, is
 *       shrunk about a point inside both it and the shell to the largest factor that fits ({@link #BISECTIONS}
 *       steps of bisection), or dropped when no part of it lies inside the shell
 *       ({@link FallbackReason#HOLE_SHRUNK}, {@link FallbackReason#HOLE_DROPPED}).</li>
 *   <li><b>The shell safety net</b> (evaluation, both morphs): where the shell itself is not valid at g, the nearer
 *       end is returned ({@link FallbackReason#INVALID_INTERMEDIATE}).</li>
 * </ol>
 * Unlike a regular evaluation, hole fitting allocates working geometry (polygons of the hole and the shell, an
 * overlay to find the centre, JTS's {@code IsValidOp}). Stateless.
 */
final class ValidityRepair {
    /** The g at which a shell plan is checked at plan time; a fold between them is left to the safety net. */
    static final double[] PROBES = {0.01, 0.05, 0.25, 0.5, 0.75, 0.95, 0.99};
    /**
     * The radii tried for the shell, as factors of r: a smaller radius keeps b vertices from reaching for far a
     * vertices (seen on NLS pair 417541109).
     */
    static final double[] RADIUS_FACTORS = {1, 0.25, 0.1, 0.05};
    /** Steps of the bisection on a hole's scale factor: the fitted hole is within 2^-10 of the largest that fits. */
    static final int BISECTIONS = 10;
    /** The largest angle tolerance tried (degrees): δ must stay below 90°. */
    static final double MAX_ANGLE_TOLERANCE = 89;

    private ValidityRepair() {
    }

    /**
     * The angle tolerances tried for the shell, in order: δ, then δ/2 (a bump's sides turn heterogeneous and
     * vanish instead of lingering at a sharp corner of b near g = 0: OSM 980924865), then 1.5 δ.
     */
    static double[] angleTolerances(double delta) {
        return new double[] {delta, delta / 2, Math.min(MAX_ANGLE_TOLERANCE, delta * 1.5)};
    }

    /** Makes the shell's plan for one radius, angle tolerance and translation of b (the frame). */
    @FunctionalInterface
    interface ShellCandidates {
        RingPlan plan(double radius, double angleTolerance, Coordinate shift, boolean forced);
    }

    /** The shell plan kept, and the radius, angle tolerance and frame it was matched with. */
    record ShellMatch(RingPlan plan, double radius, double angleTolerance, Coordinate shift) {
    }

    /**
     * The first shell plan, over angle tolerances, then frames, then radii, whose construction is simple at every
     * probe; the very first candidate (with r, δ and the first frame) when none is. With courtyard slits, all of
     * that first with the slits' corners matched by distance like any vertex, then with them given (matched to
     * the other end's corridor walls: {@link CourtyardSlit#corners}).
     */
    static ShellMatch matchShell(ShellCandidates candidates, double radius, double delta, Coordinate[] frames,
            boolean slits, GeometryFactory factory) {
        ShellMatch first = null;
        for (boolean forced : slits ? new boolean[] {false, true} : new boolean[] {false}) {
            for (double tolerance : angleTolerances(delta)) {
                for (Coordinate frame : frames) {
                    for (double factor : RADIUS_FACTORS) {
                        RingPlan candidate = candidates.plan(radius * factor, tolerance, frame, forced);
                        if (first == null) {
                            first = new ShellMatch(candidate, radius, delta, frames[0]);
                        }
                        if (probesValid(candidate, factory)) {
                            return new ShellMatch(candidate, radius * factor, tolerance, frame);
                        }
                    }
                }
            }
        }
        return first;
    }

    /**
     * Whether the shell's construction is simple at every probe (a cheap plan-time check; evaluate checks all):
     * {@link RingPlan#isSimpleAt} ({@link RingPlan#isSimple} of {@link RingPlan#at}), the exact decision of
     * {@link Validity#isSimpleShell} that tests only the side pairs whose plan-time boxes meet while every vertex is
     * in its box.
     */
    static boolean probesValid(RingPlan plan, GeometryFactory factory) {
        for (double g : PROBES) {
            if (!plan.isSimpleAt(g, factory)) { // at(g) != null && isSimple(at(g)), mostly without the coordinates
                return false;
            }
        }
        return true;
    }

    /** The shell safety net: a copy of the nearer end, a for g ≥ ½ and b below, as a reported fallback. */
    static MorphResult nearerEnd(Polygon a, Polygon b, double g) {
        return MorphResult.fallback((Polygon) (g >= 0.5 ? a : b).copy(), g, FallbackReason.INVALID_INTERMEDIATE);
    }

    /**
     * Fits each hole that does not fit (it crosses the shell or another hole, or is not simple) by shrinking it
     * about a point inside both the hole and the shell, to the largest factor that fits (bisection on the factor,
     * so the shrunk hole changes little between neighbouring g); drops it when no part of it lies inside the
     * shell. Holes are taken in order, each fitted against the shell and the holes already kept.
     *
     * @param rings the holes, closed and clockwise; null for one to leave out
     * @param centres per hole, the point a one-sided hole is scaled about (so the shrunk hole stays in step with
     *     the regular one: no jump where the fallback switches on), or null for a matched hole
     */
    static MorphResult fitHoles(GeometryFactory factory, LinearRing shellRing, Coordinate[][] rings,
            Coordinate[] centres, double g) {
        Polygon shellOnly = factory.createPolygon(shellRing);
        RingSet set = RingSet.of(shellRing.getCoordinates(), rings.length);
        List<LinearRing> kept = new ArrayList<>();
        boolean dropped = false;
        for (int i = 0; i < rings.length; i++) {
            Coordinate[] ring = rings[i];
            LinearRing fitted = null;
            if (ring != null) {
                if (set.fits(ring)) {
                    fitted = factory.createLinearRing(ring);
                } else {
                    fitted = shrinkToFit(factory, set, shellOnly, ring, centres[i]);
                }
            }
            if (fitted == null) {
                dropped = true;
            } else {
                kept.add(fitted);
                set.add(fitted.getCoordinates());
            }
        }
        Polygon p = factory.createPolygon(shellRing, kept.toArray(new LinearRing[0]));
        if (!IsValidOp.isValid(p)) {
            p = shellOnly;
            dropped = true;
        }
        return MorphResult.fallback(p, g, dropped ? FallbackReason.HOLE_DROPPED : FallbackReason.HOLE_SHRUNK);
    }

    private static LinearRing shrinkToFit(GeometryFactory factory, RingSet set, Polygon shellOnly,
            Coordinate[] ring, Coordinate fixedCentre) {
        Polygon hole = factory.createPolygon(ring);
        if (!hole.isValid()) {
            return null;
        }
        Coordinate centre = fixedCentre != null && factory.createPoint(fixedCentre).within(shellOnly)
                ? fixedCentre : OneSidedHole.centre(hole, shellOnly);
        if (centre == null) {
            return null;
        }
        double lo = 0;
        double hi = 1;
        Coordinate[] best = null;
        for (int step = 0; step < BISECTIONS; step++) {
            double f = (lo + hi) / 2;
            Coordinate[] s = OneSidedHole.scale(ring, centre, f);
            if (set.fits(s)) {
                lo = f;
                best = s;
            } else {
                hi = f;
            }
        }
        return best == null ? null : factory.createLinearRing(best);
    }
}
