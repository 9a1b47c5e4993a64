package org.tafbm.morph;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.HashSet;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.algorithm.RobustLineIntersector;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.GeometryFactory;
import org.tafbm.construction.RingPlan;
import org.tafbm.construction.Validity;
import org.tafbm.testdata.NlsPairs;

/**
 * The pairs of sides {@link RingPlan#meetingSides} lists for a courtyard plan (shell with hole, hole with hole) are
 * all that can meet while every ring is in its plan-time boxes (every pair whose sides' boxes meet at g is listed,
 * and JTS's {@link RobustLineIntersector} finds contact only there), and the polygon test given them decides as the
 * test of every pair: on the bundled NLS pairs whose holes are all matched (416821371, 416821550, ... among them),
 * over g = 0.005, 0.015, ..., 0.995.
 */
class MeetingSidesTest {
    @Test
    void listedPairsAreAllThatMeetInBoxes() {
        RobustLineIntersector li = new RobustLineIntersector();
        int plans = 0;
        int certified = 0;
        long listed = 0;
        long all = 0;
        int meetingListed = 0;
        for (NlsPairs.Pair p : NlsPairs.all()) {
            TafbmPlan plan = new TafbmMorpher().plan(p.detailed(), p.generalized());
            int[][][] meeting = plan.meetingSides();
            if (meeting == null) {
                continue;
            }
            plans++;
            GeometryFactory f = p.detailed().getFactory();
            RingPlan[] holes = plan.holePlans();
            for (int k = 0; k < 100; k++) {
                double g = 0.005 + 0.01 * k;
                Coordinate[] shell = plan.shellPlan().at(g);
                Coordinate[][] rings = new Coordinate[holes.length][];
                boolean inBoxes = shell != null && plan.shellPlan().simplicity(shell, f) == RingPlan.IN_BOXES;
                for (int i = 0; i < holes.length && inBoxes; i++) {
                    Coordinate[] c = holes[i].at(g);
                    inBoxes = c != null && holes[i].simplicity(c, f) == RingPlan.IN_BOXES;
                    rings[i] = inBoxes ? reversed(c) : null;
                }
                if (!inBoxes) {
                    continue;
                }
                certified++;
                for (int i = 0; i < holes.length; i++) {
                    for (int j = 0; j <= i; j++) {
                        Coordinate[] other = j == 0 ? shell : rings[j - 1];
                        int[] pairs = meeting[i][j];
                        Set<Long> set = new HashSet<>();
                        for (int q = 0; q < pairs.length; q += 2) {
                            set.add(((long) pairs[q] << 32) | pairs[q + 1]);
                        }
                        listed += pairs.length / 2;
                        for (int a = 0; a + 1 < rings[i].length; a++) {
                            for (int b = 0; b + 1 < other.length; b++) {
                                all++;
                                // sides whose boxes meet now lie in plan-time boxes that meet: listed
                                boolean near = new Envelope(rings[i][a], rings[i][a + 1])
                                        .intersects(new Envelope(other[b], other[b + 1]));
                                li.computeIntersection(rings[i][a], rings[i][a + 1], other[b], other[b + 1]);
                                assertThat(near || !li.hasIntersection()).isTrue();
                                if (near) {
                                    assertThat(set).as("pair %s g=%s hole %d side %d, ring %d side %d", p.id(), g, i,
                                            a, j, b).contains(((long) a << 32) | b);
                                    meetingListed++;
                                }
                            }
                        }
                    }
                }
                assertThat(Validity.isValidPolygon(shell, rings, rings.length, f, meeting))
                        .as("pair %s g=%s", p.id(), g)
                        .isEqualTo(Validity.isValidPolygon(shell, rings, rings.length, f));
            }
        }
        assertThat(plans).isGreaterThan(20);
        assertThat(certified).isGreaterThan(1_000);
        assertThat(meetingListed).isGreaterThan(100); // pairs near each other, each found listed
        assertThat(listed).isLessThan(all / 10); // what the test saves: most pairs are never tried
        System.out.printf("%d plans, %d certified evaluations, %d of %d side pairs listed, %d with boxes meeting at g%n", plans,
                certified, listed, all, meetingListed);
    }

    private static Coordinate[] reversed(Coordinate[] c) {
        Coordinate[] r = new Coordinate[c.length];
        for (int i = 0; i < c.length; i++) {
            r[i] = c[c.length - 1 - i];
        }
        return r;
    }
}
