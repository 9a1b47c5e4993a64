package org.tafbm.cli;

import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.Polygon;
import org.tafbm.frame.LocalFrame;
import org.tafbm.morph.MorphInputException;
import org.tafbm.morph.MorphPlan;
import org.tafbm.morph.MorphResult;
import org.tafbm.morph.MorphStrategy;

/**
 * One pair's plan, in the data's own coordinates: for a geographic CRS the plan is made in a local
 * equirectangular frame in metres about the detailed footprint ({@link LocalFrame}), and each result goes back
 * to degrees, so that lengths (TAFBM's match radius) mean metres and angles are not sheared by cos φ.
 */
final class PairMorph {
    private final MorphPlan plan;
    private final LocalFrame frame;

    private PairMorph(MorphPlan plan, LocalFrame frame) {
        this.plan = plan;
        this.frame = frame;
    }

    /**
     * @throws MorphInputException as the strategy throws it, or {@code no-local-frame} for geographic data within
     *     half a degree of a pole
     */
    static PairMorph plan(MorphStrategy strategy, Geometry a, Geometry b, boolean geographic) {
        if (!geographic || a == null || a.isEmpty() || b == null) {
            return new PairMorph(strategy.plan(a, b), null);
        }
        LocalFrame frame;
        try {
            frame = LocalFrame.about(a);
        } catch (IllegalArgumentException e) {
            // non-finite or polar: bad input is reported as the strategy sees it; a valid footprint at a pole has
            // no metric frame, and morphing its degrees would bend its angles, so it is reported, not morphed
            strategy.plan(a, b);
            throw new MorphInputException("no-local-frame", "The detailed footprint lies within half a degree of a"
                    + " pole: no local metric frame to morph it in (" + e.getMessage() + ")");
        }
        return new PairMorph(strategy.plan(frame.toLocal(a), frame.toLocal(b)), frame);
    }

    MorphPlan plan() {
        return plan;
    }

    /** The morph at g in the data's coordinates. */
    MorphResult evaluate(double g) {
        MorphResult r = plan.evaluate(g);
        if (frame == null) {
            return r;
        }
        Polygon back = (Polygon) frame.toGeographic(r.geometry());
        return r.isFallback() ? MorphResult.fallback(back, r.g(), r.reason()) : MorphResult.ok(back, r.g());
    }
}
