package org.tafbm.scale;

import java.util.Locale;

/**
 * Maps a map scale denominator T to the morph parameter g (g = 1 at the detailed scale T_a, g = 0 at the
 * generalized scale T_b), clamped outside [T_a, T_b].
 *
 * <ul>
 *   <li>{@link #linear(double, double)}: eq. 14 of Li, Li &amp; Xie (2017) with the linear choice of h, read as
 *       the paper's numbers read it (its "1/T" is the denominator): g = 1 − (T − T_a)/(T_b − T_a). For
 *       1:10,000 → 1:50,000 this gives g = 0.1 at 1:46,000 (the paper's Table 2).</li>
 *   <li>{@link #logarithmic(double, double)}: g = 1 − ln(T/T_a)/ln(T_b/T_a), linear in the zoom level of a web
 *       map (each zoom level halves T), so a continuous zoom morphs evenly per level.</li>
 * </ul>
 *
 * <p>Immutable and thread-safe.
 */
public final class ScaleMapping {

    /** The two mappings, by their CLI / SLD names. */
    public enum Kind {
        LINEAR("linear"),
        LOG("log");

        private final String label;

        Kind(String label) {
            this.label = label;
        }

        public String label() {
            return label;
        }

        /**
         * @throws IllegalArgumentException for a name other than {@code linear} or {@code log}
         */
        public static Kind of(String name) {
            if (name == null) {
                throw new IllegalArgumentException("Scale mapping must be 'linear' or 'log', not null");
            }
            String n = name.trim().toLowerCase(Locale.ROOT);
            if (n.equals("linear")) {
                return LINEAR;
            }
            if (n.equals("log") || n.equals("logarithmic")) {
                return LOG;
            }
            throw new IllegalArgumentException("Scale mapping must be 'linear' or 'log', not '" + name + "'");
        }
    }

    private final Kind kind;
    private final double detailedScale;
    private final double generalizedScale;
    private final double logRange;

    private ScaleMapping(Kind kind, double detailedScale, double generalizedScale) {
        if (!(detailedScale > 0) || Double.isInfinite(detailedScale)) {
            throw new IllegalArgumentException("Detailed scale denominator T_a must be a positive finite number, not "
                    + detailedScale);
        }
        if (!(generalizedScale > 0) || Double.isInfinite(generalizedScale)) {
            throw new IllegalArgumentException(
                    "Generalized scale denominator T_b must be a positive finite number, not " + generalizedScale);
        }
        if (!(detailedScale < generalizedScale)) {
            throw new IllegalArgumentException("Detailed scale denominator T_a (" + detailedScale
                    + ") must be smaller than the generalized one T_b (" + generalizedScale + ")");
        }
        this.kind = kind;
        this.detailedScale = detailedScale;
        this.generalizedScale = generalizedScale;
        this.logRange = Math.log(generalizedScale / detailedScale);
    }

    /** Eq. 14: g linear in the scale denominator. @throws IllegalArgumentException unless 0 &lt; T_a &lt; T_b */
    public static ScaleMapping linear(double detailedScale, double generalizedScale) {
        return new ScaleMapping(Kind.LINEAR, detailedScale, generalizedScale);
    }

    /** g linear in log T (even per zoom level). @throws IllegalArgumentException unless 0 &lt; T_a &lt; T_b */
    public static ScaleMapping logarithmic(double detailedScale, double generalizedScale) {
        return new ScaleMapping(Kind.LOG, detailedScale, generalizedScale);
    }

    /** The mapping of the given kind. @throws IllegalArgumentException unless 0 &lt; T_a &lt; T_b */
    public static ScaleMapping of(Kind kind, double detailedScale, double generalizedScale) {
        return new ScaleMapping(kind, detailedScale, generalizedScale);
    }

    public Kind kind() {
        return kind;
    }

    public double detailedScale() {
        return detailedScale;
    }

    public double generalizedScale() {
        return generalizedScale;
    }

    /**
     * g for the scale denominator T, clamped to [0, 1] outside [T_a, T_b].
     *
     * @throws IllegalArgumentException if T is NaN or not positive
     */
    public double g(double scaleDenominator) {
        if (!(scaleDenominator > 0)) {
            throw new IllegalArgumentException("Scale denominator must be a positive number, not " + scaleDenominator);
        }
        if (scaleDenominator <= detailedScale) {
            return 1.0;
        }
        if (scaleDenominator >= generalizedScale) {
            return 0.0;
        }
        double g = kind == Kind.LINEAR
                ? 1.0 - (scaleDenominator - detailedScale) / (generalizedScale - detailedScale)
                : 1.0 - Math.log(scaleDenominator / detailedScale) / logRange;
        return Math.max(0.0, Math.min(1.0, g));
    }

    /** The scale denominator at which this mapping gives g (the inverse of {@link #g(double)}). */
    public double scaleDenominator(double g) {
        if (!(g >= 0 && g <= 1)) {
            throw new IllegalArgumentException("g must be in [0, 1], not " + g);
        }
        return kind == Kind.LINEAR
                ? detailedScale + (1.0 - g) * (generalizedScale - detailedScale)
                : detailedScale * Math.exp((1.0 - g) * logRange);
    }

    @Override
    public String toString() {
        return "ScaleMapping[" + kind.label() + ", 1:" + detailedScale + " -> 1:" + generalizedScale + "]";
    }
}
