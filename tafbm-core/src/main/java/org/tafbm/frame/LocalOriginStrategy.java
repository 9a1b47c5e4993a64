package org.tafbm.frame;

import java.util.Objects;
import java.util.Optional;
import org.locationtech.jts.geom.CoordinateSequence;
import org.locationtech.jts.geom.CoordinateSequenceFilter;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.Polygon;
import org.tafbm.morph.LinearMorpher;
import org.tafbm.morph.MorphInputException;
import org.tafbm.morph.MorphPlan;
import org.tafbm.morph.MorphResult;
import org.tafbm.morph.MorphStrategy;
import org.tafbm.morph.TafbmMorpher;

/**
 * Any strategy, made safe for planar coordinates of any finite magnitude: a decorator that library callers,
 * the command line and the GeoTools process can put around {@link TafbmMorpher} or {@link LinearMorpher}.
 *
 * <pre>{@code
 * MorphStrategy safe = LocalOriginStrategy.of(new TafbmMorpher());      // relative match radius: scalable
 * MorphPlan plan = safe.plan(detailed, generalized);
 * }</pre>
 *
 * <ul>
 *   <li>A footprint farther than 2^32 from the origin is morphed about a local origin: the
 *       detailed footprint's first vertex, per axis, where subtracting it is exact for every vertex of both
 *       footprints (Sterbenz: x − t is exact for t/2 ≤ x ≤ 2t), else 0 on that axis. The results are moved back,
 *       so the ends are exact: at g = 1 the detailed footprint's own vertices, at g = 0 the generalized one's.
 *       Without this the shoelace area of a ring at 1e200 overflows and the morph fails inside
 *       ({@code error:internal}: "Ring b must be counter-clockwise").</li>
 *   <li>A footprint whose extent exceeds 1e150 units (its area would overflow a double)
 *       is morphed scaled down by a power of two, exact both ways, when the strategy does not depend on the
 *       scale (the default, relative match radius); with an absolute {@code --match-radius} it is refused with
 *       the reason {@code too-large-detailed} / {@code too-large-generalized}. Likewise a footprint smaller than
 *       1e-150 (down to subnormal sizes, whose area underflows to 0) is scaled up.</li>
 *   <li>An intermediate result that the move back rounds into an invalid polygon (a footprint barely larger than
 *       the coordinates' grid) is replaced by the nearer end, as {@code fallback:far-out-rounding}.</li>
 * </ul>
 * Null, empty and non-finite input goes to the strategy unchanged, which reports it. Footprints nearer than
 * 2^32 with ordinary extents are planned by the wrapped strategy itself (the same plan, no copy). Immutable,
 * thread-safe as the wrapped strategy is.
 */
public final class LocalOriginStrategy implements MorphStrategy {
    /** Beyond this |coordinate| the morph runs about a local origin (2^32: far beyond any projected CRS). */
    public static final double FAR = 0x1p32;
    /** The largest extent accepted: its square (an area) is still far from overflow. */
    public static final double LARGEST_SPAN = 1e150;
    /** The smallest extent morphed as it is (a smaller one's area underflows): scaled up when scalable. */
    public static final double SMALLEST_SPAN = 1e-150;
    private static final String LARGEST_SPAN_TEXT = "1e150";

    private final MorphStrategy inner;
    private final boolean scalable;

    private LocalOriginStrategy(MorphStrategy inner, boolean scalable) {
        this.inner = inner;
        this.scalable = scalable;
    }

    /**
     * The strategy made safe, for a strategy whose result is the same up to scale when its input is scaled (TAFBM
     * with its default, relative match radius; linear interpolation).
     *
     * @throws NullPointerException if inner is null
     */
    public static LocalOriginStrategy of(MorphStrategy inner) {
        return of(inner, true);
    }

    /**
     * The strategy made safe; see {@link #of(MorphStrategy)}.
     *
     * @param inner the strategy that morphs
     * @param scalable whether inner's result is the same up to scale when its input is scaled (false for TAFBM
     *     with an absolute match radius): then a footprint larger than 1e150 is morphed
     *     scaled down by a power of two (exact both ways) instead of refused
     * @throws NullPointerException if inner is null
     */
    public static LocalOriginStrategy of(MorphStrategy inner, boolean scalable) {
        return new LocalOriginStrategy(Objects.requireNonNull(inner, "inner"), scalable);
    }

    /** Whether footprints larger than 1e150 are scaled down rather than refused. */
    public boolean scalable() {
        return scalable;
    }

    @Override
    public String name() {
        return inner.name();
    }

    @Override
    public MorphPlan plan(Geometry detailed, Geometry generalized) {
        if (detailed == null || generalized == null || detailed.isEmpty() || generalized.isEmpty()) {
            return inner.plan(detailed, generalized);
        }
        Envelope ea = detailed.getEnvelopeInternal();
        Envelope eb = generalized.getEnvelopeInternal();
        if (!finite(ea) || !finite(eb)) {
            return inner.plan(detailed, generalized);
        }
        double span = Math.max(span(ea, "detailed"), span(eb, "generalized"));
        int k = scalable && (span > LARGEST_SPAN || (span > 0 && span < SMALLEST_SPAN)) ? Math.getExponent(span) : 0;
        Envelope all = new Envelope(ea);
        all.expandToInclude(eb);
        double far = Math.max(Math.max(Math.abs(all.getMinX()), Math.abs(all.getMaxX())),
                Math.max(Math.abs(all.getMinY()), Math.abs(all.getMaxY())));
        double tx = far < FAR ? 0 : origin(all.getMinX(), all.getMaxX(), detailed.getCoordinate().x);
        double ty = far < FAR ? 0 : origin(all.getMinY(), all.getMaxY(), detailed.getCoordinate().y);
        if (tx == 0 && ty == 0 && k == 0) {
            return inner.plan(detailed, generalized);
        }
        return new Shifted(inner.plan(toLocal(detailed, tx, ty, k), toLocal(generalized, tx, ty, k)), tx, ty, k);
    }

    private static boolean finite(Envelope e) {
        return Double.isFinite(e.getMinX()) && Double.isFinite(e.getMaxX()) && Double.isFinite(e.getMinY())
                && Double.isFinite(e.getMaxY());
    }

    /** The larger side of e; @throws MorphInputException when too large and not scalable */
    private double span(Envelope e, String role) {
        // halves: the difference of two finite doubles may overflow, the difference of their halves does not
        double half = Math.max(e.getMaxX() / 2 - e.getMinX() / 2, e.getMaxY() / 2 - e.getMinY() / 2);
        if (half > LARGEST_SPAN / 2 && !scalable) {
            throw new MorphInputException("too-large-" + role, "The " + role + " polygon spans " + 2 * half
                    + " units; beyond " + LARGEST_SPAN_TEXT + " its area overflows a double: scale the data down"
                    + " (or leave --match-radius at its default, relative to the footprint's size)");
        }
        return Math.min(Double.MAX_VALUE, 2 * half);
    }

    /** t where x − t is exact for every x in [min, max] (Sterbenz), else 0. */
    private static double origin(double min, double max, double t) {
        boolean exact = t > 0 ? min >= t / 2 && max <= 2 * t : t < 0 && max <= t / 2 && min >= 2 * t;
        return exact ? t : 0.0;
    }

    /** (x − tx, y − ty) / 2^k: exact where the origin was chosen so (the division always is). */
    private static Geometry toLocal(Geometry g, double tx, double ty, int k) {
        return transform(g, -tx, -ty, -k, true);
    }

    /** x · 2^k + tx: exact for what {@link #toLocal} made exactly. */
    private static Geometry back(Geometry g, double tx, double ty, int k) {
        return transform(g, tx, ty, k, false);
    }

    private static Geometry transform(Geometry g, double dx, double dy, int k, boolean shiftFirst) {
        Geometry copy = g.copy();
        copy.apply(new CoordinateSequenceFilter() {
            @Override
            public void filter(CoordinateSequence seq, int i) {
                double x = seq.getX(i);
                double y = seq.getY(i);
                seq.setOrdinate(i, 0, shiftFirst ? Math.scalb(x + dx, k) : Math.scalb(x, k) + dx);
                seq.setOrdinate(i, 1, shiftFirst ? Math.scalb(y + dy, k) : Math.scalb(y, k) + dy);
            }

            @Override
            public boolean isDone() {
                return false;
            }

            @Override
            public boolean isGeometryChanged() {
                return true;
            }
        });
        return copy;
    }

    /** A plan made about (tx, ty) at scale 2^-k, answering in the data's coordinates. */
    private static final class Shifted implements MorphPlan {
        private final MorphPlan plan;
        private final double tx;
        private final double ty;
        private final int k;
        private final Polygon detailed;
        private final Polygon generalized;

        Shifted(MorphPlan plan, double tx, double ty, int k) {
            this.plan = plan;
            this.tx = tx;
            this.ty = ty;
            this.k = k;
            this.detailed = (Polygon) back(plan.detailed(), tx, ty, k);
            this.generalized = (Polygon) back(plan.generalized(), tx, ty, k);
        }

        @Override
        public Polygon detailed() {
            return detailed;
        }

        @Override
        public Polygon generalized() {
            return generalized;
        }

        @Override
        public MorphResult evaluate(double g) {
            MorphResult r = plan.evaluate(g);
            Polygon back = (Polygon) back(r.geometry(), tx, ty, k);
            if (g != 0 && g != 1 && !back.isValid()) {
                return MorphResult.fallback(g >= 0.5 ? detailed : generalized, g, "far-out-rounding");
            }
            return r.isFallback() ? MorphResult.fallback(back, r.g(), r.reason()) : MorphResult.ok(back, r.g());
        }

        @Override
        public Optional<String> fallback() {
            return plan.fallback();
        }
    }
}
