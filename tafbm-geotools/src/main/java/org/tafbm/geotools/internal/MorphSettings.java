package org.tafbm.geotools.internal;

import org.geotools.process.ProcessException;
import org.tafbm.morph.TafbmOptions;
import org.tafbm.scale.ScaleMapping;

/**
 * The checked parameters of one {@code tafbm:Morph} call: which attributes hold a and b, the scale mapping, the
 * resulting g and the morph options. Every bad value is a {@link ProcessException} that names the parameter and
 * says what is expected. Immutable. Not API.
 */
public final class MorphSettings {
    private final String detailedAttribute;
    private final String generalizedAttribute;
    private final double scaleDenominator;
    private final ScaleMapping mapping;
    private final double g;
    private final TafbmOptions options;

    private MorphSettings(String detailedAttribute, String generalizedAttribute, double scaleDenominator,
            ScaleMapping mapping, TafbmOptions options) {
        this.detailedAttribute = detailedAttribute;
        this.generalizedAttribute = generalizedAttribute;
        this.scaleDenominator = scaleDenominator;
        this.mapping = mapping;
        this.g = mapping.g(scaleDenominator);
        this.options = options;
    }

    /**
     * Checks the process parameters (nulls are absent optional values).
     *
     * @param scaleDenominator a {@link Number} or a numeric string, normally {@code env('wms_scale_denominator')}
     * @throws ProcessException for a missing required value, a non-numeric or non-positive scale, T_a ≥ T_b, an
     *     unknown mapping, or an option outside its range
     */
    public static MorphSettings of(String generalizedGeometry, String detailedGeometry, Object scaleDenominator,
            Number detailedScale, Number generalizedScale, String mapping, Number angleTolerance,
            Number matchRadius) {
        String generalized = attributeName("generalizedGeometry", generalizedGeometry, true);
        String detailed = attributeName("detailedGeometry", detailedGeometry, false);
        double ta = required("detailedScale", "T_a, the detailed scale denominator, e.g. 10000", detailedScale);
        double tb = required("generalizedScale", "T_b, the generalized scale denominator, e.g. 50000",
                generalizedScale);
        ScaleMapping.Kind kind;
        try {
            kind = mapping == null || mapping.isBlank() ? ScaleMapping.Kind.LINEAR : ScaleMapping.Kind.of(mapping);
        } catch (IllegalArgumentException e) {
            throw new ProcessException("tafbm:Morph: parameter mapping must be 'linear' (eq. 14) or 'log', not '"
                    + mapping + "'");
        }
        ScaleMapping sm;
        try {
            sm = ScaleMapping.of(kind, ta, tb);
        } catch (IllegalArgumentException e) {
            throw new ProcessException("tafbm:Morph: detailedScale and generalizedScale: " + e.getMessage());
        }
        double t = scale(scaleDenominator);
        TafbmOptions options = TafbmOptions.defaults();
        try {
            if (angleTolerance != null) {
                options = options.withAngleTolerance(angleTolerance.doubleValue());
            }
        } catch (IllegalArgumentException e) {
            throw new ProcessException("tafbm:Morph: parameter angleTolerance: " + e.getMessage());
        }
        try {
            if (matchRadius != null) {
                options = options.withMatchRadius(matchRadius.doubleValue());
            }
        } catch (IllegalArgumentException e) {
            throw new ProcessException("tafbm:Morph: parameter matchRadius: " + e.getMessage());
        }
        return new MorphSettings(detailed, generalized, t, sm, options);
    }

    /** Checks only the attribute names (what {@code invertQuery} needs). */
    public static String[] attributes(String generalizedGeometry, String detailedGeometry) {
        return new String[] {attributeName("generalizedGeometry", generalizedGeometry, true),
            attributeName("detailedGeometry", detailedGeometry, false)};
    }

    private static String attributeName(String param, String value, boolean required) {
        if (value == null || value.isBlank()) {
            if (required) {
                throw new ProcessException("tafbm:Morph: parameter " + param
                        + " is required: the name of the attribute holding the "
                        + (param.startsWith("generalized") ? "generalized footprint b" : "detailed footprint a"));
            }
            return null;
        }
        return value.trim();
    }

    private static double required(String param, String meaning, Number value) {
        if (value == null) {
            throw new ProcessException("tafbm:Morph: parameter " + param + " is required (" + meaning + ")");
        }
        return value.doubleValue();
    }

    private static double scale(Object value) {
        if (value == null) {
            throw new ProcessException("tafbm:Morph: parameter scaleDenominator is required; in SLD pass "
                    + "env('wms_scale_denominator'), which GeoServer sets for every GetMap");
        }
        double t;
        if (value instanceof Number n) {
            t = n.doubleValue();
        } else {
            String s = value.toString().trim();
            try {
                t = Double.parseDouble(s);
            } catch (NumberFormatException e) {
                throw new ProcessException("tafbm:Morph: parameter scaleDenominator must be a number or a numeric "
                        + "string, not '" + value + "'");
            }
        }
        if (!(t > 0) || Double.isInfinite(t)) {
            throw new ProcessException("tafbm:Morph: parameter scaleDenominator must be a positive finite number, "
                    + "not " + value);
        }
        return t;
    }

    /** The attribute holding a, or {@code null} for the default geometry. */
    public String detailedAttribute() {
        return detailedAttribute;
    }

    /** The attribute holding b. */
    public String generalizedAttribute() {
        return generalizedAttribute;
    }

    public double scaleDenominator() {
        return scaleDenominator;
    }

    public ScaleMapping mapping() {
        return mapping;
    }

    /** g = mapping(scale), in [0, 1]: 1 gives a, 0 gives b. */
    public double g() {
        return g;
    }

    public TafbmOptions options() {
        return options;
    }

    @Override
    public String toString() {
        return "MorphSettings[a=" + (detailedAttribute == null ? "<default geometry>" : detailedAttribute) + ", b="
                + generalizedAttribute + ", 1:" + scaleDenominator + " -> g=" + g + ", " + mapping + ", " + options
                + "]";
    }
}
