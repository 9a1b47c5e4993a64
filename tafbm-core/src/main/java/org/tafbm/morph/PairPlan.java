package org.tafbm.morph;

import java.util.Optional;
import org.locationtech.jts.geom.Polygon;

/**
 * What every plan of this package holds the same way: its private copies of a and b, handed out only as copies,
 * and no whole-plan fallback. Package-private.
 */
abstract class PairPlan implements MorphPlan {
    /** The plan's own copies: never handed out, never mutated. */
    protected final Polygon a;
    protected final Polygon b;

    PairPlan(Polygon a, Polygon b) {
        this.a = a;
        this.b = b;
    }

    /** A copy of a: the plan's own stays out of reach of callers. */
    @Override
    public final Polygon detailed() {
        return (Polygon) a.copy();
    }

    /** A copy of b. */
    @Override
    public final Polygon generalized() {
        return (Polygon) b.copy();
    }

    @Override
    public Optional<String> fallback() {
        return Optional.empty();
    }
}
