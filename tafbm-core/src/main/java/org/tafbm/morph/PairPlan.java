package org.tafbm.morph;

import java.util.Optional;
import org.locationtech.jts.geom.Polygon;

/**
 * What every plan of this package does the same way: its private copies of a and b, handed out only as copies,
 * the exact ends, and no whole-plan fallback. Package-private.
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

    /**
     * Checks g, and gives the result at the ends (a copy of a at g = 1, of b at g = 0: their own vertices), null
     * in between.
     *
     * @throws IllegalArgumentException if g is NaN or outside [0, 1]
     */
    protected final MorphResult atEnd(double g) {
        org.tafbm.internal.InputChecks.g(g);
        if (g == 1.0) {
            return MorphResult.ok((Polygon) a.copy(), g);
        }
        if (g == 0.0) {
            return MorphResult.ok((Polygon) b.copy(), g);
        }
        return null;
    }

    @Override
    public Optional<String> fallback() {
        return Optional.empty();
    }
}
