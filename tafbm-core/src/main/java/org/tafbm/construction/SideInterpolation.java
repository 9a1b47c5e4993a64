package org.tafbm.construction;

import org.tafbm.internal.InputChecks;

/**
 * The side lengths of one subset at g (Li, Li &amp; Xie 2017, eq. 10-13): the sides of a that map to one side of b,
 * heterogeneous sides shrinking to nothing and homogeneous sides sharing the growth to b's side in proportion to
 * their length. {@link RingPlan} builds its plans from this function.
 *
 * <ul>
 *   <li>heterogeneous: t(g) = g·t, i.e. Δt_diff = −t·(1 − g) (eq. 10)</li>
 *   <li>homogeneous: t(g) = t + (1 − g)·(t / t_sametotal)·(t_b − t_sametotal) (eq. 11-13)</li>
 * </ul>
 * With no homogeneous side eq. 12 has no answer (t_sametotal = 0); {@link #lengths} then returns the
 * heterogeneous lengths only and the caller adds b's side (the morph grows it as (1 − g)·t_b).
 */
public final class SideInterpolation {
    private SideInterpolation() {
    }

    /**
     * The lengths of a subset's sides at g.
     *
     * @param lengths the sides' lengths in a (t_a), non-negative
     * @param homogeneous which sides are homogeneous (eq. 7)
     * @param bLength the length of the matched b side (t_b), non-negative
     * @param g in [0, 1]
     * @throws IllegalArgumentException on arrays of different length, negative lengths, g outside [0, 1]
     */
    public static double[] lengths(double[] lengths, boolean[] homogeneous, double bLength, double g) {
        if (lengths.length != homogeneous.length) {
            throw new IllegalArgumentException("lengths and homogeneous differ in size: " + lengths.length + " vs "
                    + homogeneous.length);
        }
        if (!(bLength >= 0)) {
            throw new IllegalArgumentException("b side length must be non-negative, not " + bLength);
        }
        InputChecks.g(g);
        for (int i = 0; i < lengths.length; i++) {
            if (!(lengths[i] >= 0)) {
                throw new IllegalArgumentException("side " + i + " has a negative length " + lengths[i]);
            }
        }
        double[] out = new double[lengths.length];
        lengths(lengths, homogeneous, 0, lengths.length, bLength, g, out);
        return out;
    }

    /**
     * {@link #lengths(double[], boolean[], double, double)} of the sides from .. to − 1 of the arrays, into the same
     * places of out, unchecked (the caller's lengths are distances, its g in [0, 1]): the same arithmetic, without
     * the copies.
     */
    static void lengths(double[] lengths, boolean[] homogeneous, int from, int to, double bLength, double g,
            double[] out) {
        double same = 0;
        for (int i = from; i < to; i++) {
            if (homogeneous[i]) {
                same += lengths[i];
            }
        }
        for (int i = from; i < to; i++) {
            out[i] = homogeneous[i] && same > 0
                    ? lengths[i] + (1 - g) * (lengths[i] / same) * (bLength - same) // eq. 12, 13
                    : g * lengths[i]; // eq. 10
        }
    }
}
