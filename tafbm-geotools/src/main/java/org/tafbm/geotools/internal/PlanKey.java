package org.tafbm.geotools.internal;

import java.util.Arrays;
import java.util.Objects;

/**
 * The cache key of a morph plan: the content of both geometries (their 2D WKB: type, ring structure and every
 * coordinate) and a context string (strategy, options, working frame). Keyed on content, not on feature id, so
 * an edited building never reuses the plan of its old shape, and two layers holding the same pair share it.
 * Immutable. Not API.
 */
public final class PlanKey {
    private final byte[] detailed;
    private final byte[] generalized;
    private final String context;
    private final int hash;

    /** The arrays are owned by the key from now on: do not change them. */
    public PlanKey(byte[] detailed, byte[] generalized, String context) {
        this.detailed = Objects.requireNonNull(detailed, "detailed");
        this.generalized = Objects.requireNonNull(generalized, "generalized");
        this.context = Objects.requireNonNull(context, "context");
        int h = Arrays.hashCode(detailed);
        h = 31 * h + Arrays.hashCode(generalized);
        this.hash = 31 * h + context.hashCode();
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof PlanKey k && k.hash == hash && Arrays.equals(k.detailed, detailed)
                && Arrays.equals(k.generalized, generalized) && k.context.equals(context);
    }

    @Override
    public int hashCode() {
        return hash;
    }

    @Override
    public String toString() {
        return "PlanKey[" + detailed.length + "+" + generalized.length + " bytes, " + context + "]";
    }
}
