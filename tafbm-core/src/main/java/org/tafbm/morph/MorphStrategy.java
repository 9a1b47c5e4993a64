package org.tafbm.morph;

import org.locationtech.jts.geom.Geometry;

/**
 * A way of morphing one building footprint into another: TAFBM ({@link TafbmMorpher}) and the linear vertex
 * interpolation baseline ({@link LinearMorpher}) both implement it, so that tests, the command line and the
 * benchmarks compare them on the same footing.
 *
 * <p>The convention is the paper's: {@code a} is the detailed footprint (large scale 1:T_a), {@code b} the
 * generalized one (small scale 1:T_b); a plan evaluated at g = 1 gives a, at g = 0 gives b.
 *
 * <p>Implementations are immutable and thread-safe; so are the plans they make.
 */
public interface MorphStrategy {

    /** A short lower-case name ({@code "tafbm"}, {@code "linear"}) used by the CLI and in reports. */
    String name();

    /**
     * Precomputes everything that does not depend on g.
     *
     * @param detailed a, a {@code Polygon} or a {@code MultiPolygon} of exactly one part
     * @param generalized b, same types
     * @return an immutable plan, safe to share between threads
     * @throws MorphInputException when either geometry is null, empty, not polygonal, of more than one part,
     *     invalid or has non-finite coordinates; {@link MorphInputException#reason()} names which
     */
    MorphPlan plan(Geometry detailed, Geometry generalized);
}
