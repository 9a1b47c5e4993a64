package org.tafbm.morph;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Coordinate;

/**
 * {@link SpikeSteadiness#moveBound} bounds a step's vertex bound from above, rounding included: the premise of
 * worthSearching's early exits (a wrong bound would skip a slot search that could keep a spike). Regression from
 * the session-6 review: at map coordinates (5e5 m) a vertex of a nearly straight corner moved almost square to
 * both its sides made the vertex bound exceed the move times the relative slack by up to ~3e-12 (the foot points'
 * absolute rounding).
 */
class SpikeSteadinessTest {
    @Test
    void theMoveBoundHoldsTheVertexBoundAtNearlyStraightCornersFarFromTheOrigin() {
        Random rnd = new Random(1);
        int beyondRelative = 0;
        int trials = 100_000;
        for (int trial = 0; trial < trials; trial++) {
            double x0 = 5e5 + rnd.nextDouble() * 1e4;
            double y0 = 2e5 + rnd.nextDouble() * 1e4;
            double angle = rnd.nextDouble() * Math.PI * 2;
            double c = Math.cos(angle);
            double s = Math.sin(angle);
            double bend = -1e-4 * (0.5 + rnd.nextDouble()); // vertex 2 slightly off the line 1-3
            double h = 1e-3 * (1 + 50 * rnd.nextDouble()); // vertex 1's move, nearly square to its sides
            double along = -h * Math.abs(bend) / 40 * (0.2 + 1.6 * rnd.nextDouble());
            double[][] local = {{0, 0}, {20, 0}, {40, bend}, {40, 20}, {0, 20}};
            Coordinate[] q = new Coordinate[6];
            Coordinate[] p = new Coordinate[6];
            double moved = 0;
            double ordinate = 0;
            for (int i = 0; i < 5; i++) {
                double lx = local[i][0];
                double ly = local[i][1];
                q[i] = new Coordinate(x0 + c * lx - s * ly, y0 + s * lx + c * ly);
                double mx = i == 1 ? lx + along : lx;
                double my = i == 1 ? ly - h : ly;
                p[i] = i == 1 ? new Coordinate(x0 + c * mx - s * my, y0 + s * mx + c * my) : new Coordinate(q[i]);
                double dx = p[i].x - q[i].x;
                double dy = p[i].y - q[i].y;
                moved = Math.max(moved, dx * dx + dy * dy);
                ordinate = Math.max(ordinate, Math.max(Math.max(Math.abs(p[i].x), Math.abs(p[i].y)),
                        Math.max(Math.abs(q[i].x), Math.abs(q[i].y))));
            }
            q[5] = new Coordinate(q[0]);
            p[5] = new Coordinate(p[0]);
            double bound = SpikeSteadiness.vertexBound(p, q);
            assertThat(bound).as("trial %d", trial).isLessThanOrEqualTo(SpikeSteadiness.moveBound(moved, ordinate));
            beyondRelative += bound > Math.sqrt(moved) * SpikeSteadiness.BOUND_SLACK ? 1 : 0;
        }
        // the inputs do reach the case the absolute term is for
        assertThat(beyondRelative).isPositive();
    }
}
