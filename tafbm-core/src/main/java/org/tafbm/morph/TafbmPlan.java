package org.tafbm.morph;

import java.util.List;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.LinearRing;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.impl.CoordinateArraySequence;
import org.locationtech.jts.geom.impl.CoordinateArraySequenceFactory;
import org.tafbm.construction.RingPlan;
import org.tafbm.construction.Validity;

/**
 * The TAFBM morph plan of one footprint pair, made by {@link TafbmMorpher}. Immutable and thread-safe: every
 * evaluation reads only final arrays. A regular evaluation allocates only its result (and, for rings of more
 * than {@value org.tafbm.construction.Validity#SCAN_LIMIT} vertices, JTS's {@code IsValidOp}); a fallback's
 * repair allocates working geometry as well.
 *
 * <p>{@link #evaluate(double)} promises a valid polygon at every g:
 * <ul>
 *   <li>g = 1 gives a copy of a (its own vertices), g = 0 a copy of b.</li>
 *   <li>In between, the TAFBM construction ({@link org.tafbm.construction.RingPlan}) for the shell and each matched
 *       hole, and holes present on one side only scaled by g (a's) or 1 − g (b's) about a point inside both the
 *       hole and the other end's footprint (so a's courtyard vanishes into b's material and b's appears out of
 *       a's), so they appear or vanish continuously. A courtyard open in one end and closed in the other is part of
 *       the shell's ring, joined by a slit ({@link TafbmMorpher}); near the end where it is closed (g &lt; GATE, or
 *       g &gt; 1 − GATE) the ring is cut at the slit into the shell and that hole ({@link RingPlan#atCut}). A slot of
 *       a that b fills closes through a zero-width spike of b's shell or matched hole, cut away the same way for
 *       g &lt; GATE (a cut without a hole).</li>
 *   <li>Every result is checked. Where the construction is not valid, a fallback gives a valid polygon and says
 *       so ({@link MorphResult#reason()}, {@link FallbackReason}), all by the package's one repair:
 *       {@code hole-shrunk} (a hole that would cross the shell or another hole is shrunk, about a point inside
 *       both it and the shell, to the largest size that fits; a matched hole whose own construction is not simple
 *       at g is replaced by the nearer end's hole first),
 *       {@code hole-dropped} (no part of the hole lies inside the shell),
 *       {@code invalid-intermediate} (the shell itself is not simple at this g: the nearer end, a for g ≥ ½ and
 *       b below, is returned).</li>
 * </ul>
 */
public final class TafbmPlan extends PairPlan {
    private final GeometryFactory factory;
    private final RingPlan shell;
    private final MatchedHole[] matchedHoles;
    private final OneSidedHole[] oneSidedHoles;
    /** matchedHoles.length + oneSidedHoles.length, kept so that a hole-free plan's at(g) reads neither array. */
    private final int holeCount;
    /**
     * For a plan whose holes are all matched: per hole i, the pairs of sides that can meet while every ring is in
     * its plan-time boxes ({@link RingPlan#meetingSides}): [i][0] with the shell, [i][1 + j] with hole j &lt; i;
     * null otherwise (or where a plan has no boxes).
     */
    private final int[][][] meeting;
    /** Per hole (matched first, then one-sided): the point a shrunk stand-in is scaled about, or null (find one). */
    private final Coordinate[] holeCentres;
    private final double matchRadius;
    private final double angleTolerance;
    /** The shell plan's cuts ({@link RingPlan#atCut}) of courtyard gates closing at b and opening from a. */
    private final int[][] closing;
    private final int[][] opening;

    TafbmPlan(Polygon a, Polygon b, RingPlan shell, List<MatchedHole> matchedHoles, List<OneSidedHole> oneSidedHoles,
            int[][] closing, int[][] opening, double matchRadius, double angleTolerance) {
        super(a, b);
        this.closing = closing;
        this.opening = opening;
        this.matchRadius = matchRadius;
        this.angleTolerance = angleTolerance;
        this.factory = a.getFactory();
        this.shell = shell;
        this.matchedHoles = matchedHoles.toArray(new MatchedHole[0]);
        this.oneSidedHoles = oneSidedHoles.toArray(new OneSidedHole[0]);
        this.holeCount = this.matchedHoles.length + this.oneSidedHoles.length;
        this.meeting = this.oneSidedHoles.length == 0 ? meetingSides(shell, this.matchedHoles) : null;
        // courtyards shut at their gate come last and are never shrunk about a fixed centre
        this.holeCentres = new Coordinate[this.matchedHoles.length + this.oneSidedHoles.length + closing.length
                + opening.length];
        for (int j = 0; j < this.oneSidedHoles.length; j++) {
            holeCentres[this.matchedHoles.length + j] = this.oneSidedHoles[j].centre();
        }
    }

    /**
     * A hole matched between a and b: its TAFBM plan, and its two ends (closed, clockwise) as the stand-in where
     * the construction is not simple at some g (the nearer end, shrunk to fit by the hole repair).
     */
    record MatchedHole(RingPlan plan, Coordinate[] ofA, Coordinate[] ofB, int[][] spikes) {
        /** The hole's ring at g (closed, counter-clockwise as built): its slots' spikes cut away below GATE. */
        Coordinate[] at(double g) {
            if (spikes.length == 0 || g >= GATE) {
                return plan.at(g);
            }
            Coordinate[][] cut = plan.atCut(g, spikes);
            return cut == null ? null : cut[0];
        }
    }

    /** {@link #meeting} of a shell and its matched holes (handed out reversed, clockwise), or null. */
    private static int[][][] meetingSides(RingPlan shell, MatchedHole[] holes) {
        if (holes.length == 0) {
            return null;
        }
        int[][][] m = new int[holes.length][][];
        for (int i = 0; i < holes.length; i++) {
            m[i] = new int[1 + i][];
            m[i][0] = RingPlan.meetingSides(holes[i].plan(), true, shell, false);
            for (int j = 0; j < i; j++) {
                m[i][1 + j] = RingPlan.meetingSides(holes[i].plan(), true, holes[j].plan(), true);
            }
            for (int[] pairs : m[i]) {
                if (pairs == null) {
                    return null;
                }
            }
        }
        return m;
    }

    /** The shell's plan (package tests: the rings and the pairs {@link #meeting} vouches for). */
    RingPlan shellPlan() {
        return shell;
    }

    /** The matched holes' plans, in the order of the result's holes. */
    RingPlan[] holePlans() {
        RingPlan[] p = new RingPlan[matchedHoles.length];
        for (int i = 0; i < p.length; i++) {
            p[i] = matchedHoles[i].plan();
        }
        return p;
    }

    /** {@link #meeting}: null unless every hole is matched and every plan has boxes. */
    int[][][] meetingSides() {
        return meeting;
    }

    /** The match radius r the shell's segmentation used (smaller than the option's when the shell was rematched). */
    public double matchRadius() {
        return matchRadius;
    }

    /** The angle tolerance δ (degrees) the shell's classification used (other than the option's when rematched). */
    public double angleTolerance() {
        return angleTolerance;
    }

    /** Number of homogeneous sides of the shell (eq. 7). */
    public int shellHomogeneousSides() {
        return shell.homogeneousSides();
    }

    /** Holes matched between a and b (morphed), and holes on one side only (scaled). */
    public int matchedHoles() {
        return matchedHoles.length;
    }

    public int unmatchedHoles() {
        return oneSidedHoles.length;
    }

    /**
     * Courtyards whose gate closes between a and b: holes of b that are notches in a, joined to the shell by a slit
     * so that a's notch morphs into them; they are holes of the result for g &lt; {@link #GATE}.
     */
    public int closingGates() {
        int gates = 0;
        for (int[] c : closing) {
            gates += RingPlan.hasHole(c) ? 1 : 0; // a slot's spike (SlotSpike) is cut too, but is no gate
        }
        return gates;
    }

    /**
     * Slots of a that b fills closed across their width ({@link SlotSpike}): the spikes of the shell's ring and of
     * the matched holes' rings, each cut away for g &lt; {@link #GATE}.
     */
    public int closedSlots() {
        int slots = 0;
        for (int[] c : closing) {
            slots += RingPlan.hasHole(c) ? 0 : 1;
        }
        for (MatchedHole h : matchedHoles) {
            slots += h.spikes().length;
        }
        return slots;
    }

    /** Courtyards whose gate opens: holes of a that are notches in b; holes of the result for g &gt; 1 − GATE. */
    public int openingGates() {
        return opening.length;
    }

    /**
     * How near its end a courtyard's gate is shut: the slit's walls, which meet at that end, are dropped there and
     * the courtyard is a hole (the corridor left is narrower than GATE times the mouth's width in the other end).
     */
    public static final double GATE = 1.0 / 256;

    /** The cuts active at g: the gates that are shut there. */
    private int[][] shutAt(double g) {
        boolean close = g < GATE && closing.length > 0;
        boolean open = g > 1 - GATE && opening.length > 0;
        if (close && open) {
            int[][] both = java.util.Arrays.copyOf(closing, closing.length + opening.length);
            System.arraycopy(opening, 0, both, closing.length, opening.length);
            return both;
        }
        return close ? closing : open ? opening : null;
    }

    @Override
    public MorphResult evaluate(double g) {
        MorphResult end = atEnd(g);
        if (end != null) {
            return end;
        }
        int[][] shut = shutAt(g);
        Coordinate[][] cut = shut == null ? null : shell.atCut(g, shut);
        Coordinate[] outer = shut == null ? shell.at(g) : cut == null ? null : cut[0];
        int shellState = outer == null ? RingPlan.NOT_SIMPLE : shell.simplicity(outer, factory);
        if (shellState == RingPlan.NOT_SIMPLE) {
            return ValidityRepair.nearerEnd(a, b, g);
        }
        LinearRing shellRing = ring(outer);
        int courtyards = cut == null ? 0 : cut.length - 1;
        int holes = holeCount + courtyards;
        if (holes == 0) {
            return MorphResult.ok(factory.createPolygon(shellRing, NO_HOLES), g);
        }
        Coordinate[][] rings = new Coordinate[holes][];
        for (int k = 0; k < courtyards; k++) {
            rings[matchedHoles.length + oneSidedHoles.length + k] = cut[k + 1];
        }
        int inBoxes = matchedHolesAt(g, rings);
        boolean broken = inBoxes < 0;
        // every ring as at(g) builds it and in its boxes: only the pairs of sides whose boxes meet can meet
        int[][][] vouched = shut == null && shellState == RingPlan.IN_BOXES && inBoxes == matchedHoles.length
                ? meeting : null;
        int vanished = 0;
        for (int j = 0; j < oneSidedHoles.length; j++) {
            rings[matchedHoles.length + j] = oneSidedHoles[j].at(g);
            if (rings[matchedHoles.length + j] == null) {
                vanished++;
            }
        }
        if (vanished == 0) {
            return finish(shellRing, rings, holeCentres, broken, vouched, g);
        }
        // a one-sided courtyard shrunk below a nanometre-scale size this close to its end
        Coordinate[][] present = new Coordinate[holes - vanished][];
        Coordinate[] centres = new Coordinate[holes - vanished];
        int kept = 0;
        for (int i = 0; i < holes; i++) {
            if (rings[i] != null) {
                centres[kept] = holeCentres[i];
                present[kept++] = rings[i];
            }
        }
        if (present.length == 0) {
            return MorphResult.ok(factory.createPolygon(shellRing), g);
        }
        return finish(shellRing, present, centres, broken, null, g);
    }

    /**
     * Fills the first rings with the matched holes at g (closed, clockwise); where a hole's construction is not
     * simple, the nearer end's hole stands in, and the repair shrinks it to fit. Returns −1 if one did, else how
     * many holes are {@link RingPlan#IN_BOXES} as their plan's at(g) built them (not cut at a slot's spike).
     */
    private int matchedHolesAt(double g, Coordinate[][] rings) {
        boolean broken = false;
        int inBoxes = 0;
        for (int i = 0; i < matchedHoles.length; i++) {
            MatchedHole h = matchedHoles[i];
            Coordinate[] c = h.at(g);
            int state = c == null ? RingPlan.NOT_SIMPLE : h.plan().simplicity(c, factory);
            if (state == RingPlan.NOT_SIMPLE) {
                broken = true;
                rings[i] = copy(g >= 0.5 ? h.ofA() : h.ofB()); // results own their points
            } else {
                inBoxes += state == RingPlan.IN_BOXES && (h.spikes().length == 0 || g >= GATE) ? 1 : 0;
                rings[i] = reversed(c);
            }
        }
        return broken ? -1 : inBoxes;
    }

    private MorphResult finish(LinearRing shellRing, Coordinate[][] rings, Coordinate[] centres, boolean broken,
            int[][][] vouched, double g) {
        // the shell passed shell.isSimple and, unless broken, every matched hole its plan's isSimple (same rule)
        if (!broken && Validity.isValidPolygon(shellRing.getCoordinates(), rings, matchedHoles.length, factory,
                vouched)) {
            return MorphResult.ok(polygon(shellRing, rings), g);
        }
        return ValidityRepair.fitHoles(factory, shellRing, rings, centres, g);
    }

    /**
     * The holes of a hole-free result, shared: JTS's Polygon makes a new empty array for null holes (Polygon's
     * constructor, jts-core 1.20), and an empty array cannot change.
     */
    private static final LinearRing[] NO_HOLES = new LinearRing[0];

    private Polygon polygon(LinearRing shellRing, Coordinate[][] rings) {
        LinearRing[] holes = new LinearRing[rings.length];
        for (int i = 0; i < holes.length; i++) {
            holes[i] = ring(rings[i]);
        }
        return factory.createPolygon(shellRing, holes);
    }

    /**
     * A ring of new plain coordinates this evaluation built: with JTS's default sequence factory, the sequence it
     * would make (dimension 3, no measures) without its scan of every coordinate for the dimension.
     */
    private LinearRing ring(Coordinate[] built) {
        if (factory.getCoordinateSequenceFactory() == CoordinateArraySequenceFactory.instance()) {
            return factory.createLinearRing(new CoordinateArraySequence(built, 3, 0));
        }
        return factory.createLinearRing(built);
    }

    private static Coordinate[] copy(Coordinate[] c) {
        Coordinate[] r = new Coordinate[c.length];
        for (int i = 0; i < c.length; i++) {
            r[i] = c[i].copy();
        }
        return r;
    }

    /** Reverses a ring the plan has just built, in place (it is the result's own array: no second copy). */
    private static Coordinate[] reversed(Coordinate[] c) {
        for (int i = 0, j = c.length - 1; i < j; i++, j--) {
            Coordinate t = c[i];
            c[i] = c[j];
            c[j] = t;
        }
        return c;
    }
}
