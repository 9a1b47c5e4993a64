package org.tafbm.cli.render;

import java.util.Objects;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.Polygon;
import org.tafbm.morph.MorphPlan;
import org.tafbm.morph.MorphResult;

/**
 * One building to draw: its id and its morph plan (a = {@code plan.detailed()}, b = {@code plan.generalized()}).
 * Immutable, as the plan is.
 */
public record Building(String id, MorphPlan plan) {
    public Building {
        Objects.requireNonNull(id, "id");
        Objects.requireNonNull(plan, "plan");
    }

    public Polygon detailed() {
        return plan.detailed();
    }

    public Polygon generalized() {
        return plan.generalized();
    }

    public MorphResult at(double g) {
        return plan.evaluate(g);
    }

    /** The envelope of a and b together. */
    public Envelope extent() {
        Envelope e = new Envelope(plan.detailed().getEnvelopeInternal());
        e.expandToInclude(plan.generalized().getEnvelopeInternal());
        return e;
    }
}
