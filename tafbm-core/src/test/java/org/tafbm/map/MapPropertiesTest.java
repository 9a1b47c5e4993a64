package org.tafbm.map;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.util.AffineTransformation;
import org.locationtech.jts.operation.overlayng.OverlayNGRobust;
import org.locationtech.jts.operation.valid.IsValidOp;
import org.tafbm.metrics.Rectilinearity;

/**
 * Invariants of the n:1 morph on random blocks: 2-5 rectangular buildings on a street grid, turned anywhere,
 * merged into their bounding block (the envelope of their union, turned with them) with a random margin. Fixed
 * seed, so CI runs the same 100 maps every time.
 */
class MapPropertiesTest {
    private static final GeometryFactory F = new GeometryFactory();

    @Property(tries = 100, seed = "20261215")
    void aggregatesAreValidExactAtTheEndsRectilinearAndMonotone(@ForAll long seed) {
        Random r = new Random(seed);
        double turn = r.nextDouble() * Math.PI;
        AffineTransformation rot = AffineTransformation.rotationInstance(turn);
        List<MapFeature> members = new ArrayList<>();
        List<String> ids = new ArrayList<>();
        int n = 2 + r.nextInt(4);
        double x = 0;
        for (int i = 0; i < n; i++) {
            double w = 5 + r.nextDouble() * 15;
            double h = 5 + r.nextDouble() * 15;
            members.add(MapFeature.of("m" + i, rot.transform(rect(x, r.nextDouble() * 4, x + w, h))));
            ids.add("m" + i);
            x += w + 0.5 + r.nextDouble() * 4; // gaps of 0.5 to 4.5 m
        }
        List<Geometry> parts = members.stream().map(MapFeature::geometry).toList();
        Geometry union = OverlayNGRobust.union(F.buildGeometry(parts));
        Geometry unturned = AffineTransformation.rotationInstance(-turn).transform(union);
        double margin = r.nextDouble() * 3;
        org.locationtech.jts.geom.Envelope e = unturned.getEnvelopeInternal();
        e.expandBy(margin);
        Geometry block = rot.transform(F.toGeometry(e));
        FeaturePlan p = new MapMorpher().planFeature(new MapRelation(Relation.AGGREGATION, ids, List.of("B")),
                members, List.of(MapFeature.of("B", block)));
        assertThat(p.evaluate(1).orElseThrow().geometry().equalsExact(union)).isTrue();
        assertThat(p.evaluate(0).orElseThrow().geometry().equalsExact(block)).isTrue();
        double previous = union.getArea();
        for (int k = 19; k >= 1; k--) {
            MorphedFeature m = p.evaluate(k / 20.0).orElseThrow();
            Geometry mid = m.geometry();
            assertThat(m.status()).isEqualTo("ok");
            assertThat(IsValidOp.isValid(mid)).as("g %s", k / 20.0).isTrue();
            for (int i = 0; i < mid.getNumGeometries(); i++) {
                assertThat(Rectilinearity.isRectilinear((Polygon) mid.getGeometryN(i), 0.5, 0.01))
                        .as("g %s part %d", k / 20.0, i).isTrue();
            }
            // the members lie inside the block: the drawn area only grows, and stays within the block
            assertThat(mid.getArea()).isGreaterThanOrEqualTo(previous - 1e-6);
            assertThat(block.buffer(1e-6).covers(mid)).isTrue();
            previous = mid.getArea();
        }
    }

    /**
     * Random courtyards with 2-4 gates: a yard of 12-30 × 10-25 m inside wings 6-14 m deep, each of 2-4 of its
     * sides cut by one gate of 2-6 m (straight cuts, so the gate's walls are parallel) at a random place, the
     * pieces the members; the block is their outline grown by 0.5-3 m with the yard, shrunk by 0-2 m, as its
     * hole; turned anywhere and placed in EPSG:3067. Each keeps its courtyard (CourtyardGatesTest's sweep at
     * g step 0.01: valid, ends exact, the hole's open share never falls, parts only join, the yard enclosed once
     * and then at every g, MapEvaluation without a jump), the hole count changes once, and the members are as
     * many parts as there are gates at g = 1.
     */
    @Property(tries = 40, seed = "20261221")
    void courtyardsWithSeveralGatesKeepTheirCourtyard(@ForAll long seed) {
        Random r = new Random(seed);
        double w = 12 + r.nextDouble() * 18;
        double h = 10 + r.nextDouble() * 15;
        double depth = 6 + r.nextDouble() * 8;
        Geometry ring = rect(-depth, -depth, w + depth, h + depth).difference(rect(0, 0, w, h));
        List<Integer> sides = new ArrayList<>(List.of(0, 1, 2, 3));
        java.util.Collections.shuffle(sides, r);
        int gates = 2 + r.nextInt(3);
        List<Geometry> cuts = new ArrayList<>();
        for (int i = 0; i < gates; i++) {
            int side = sides.get(i);
            double length = side % 2 == 0 ? w : h;
            double width = 2 + r.nextDouble() * 4;
            double at = r.nextDouble() * (length - width);
            cuts.add(switch (side) {
                case 0 -> rect(at, -depth - 1, at + width, 1); // south
                case 1 -> rect(w - 1, at, w + depth + 1, at + width); // east
                case 2 -> rect(at, h - 1, at + width, h + depth + 1); // north
                default -> rect(-depth - 1, at, 1, at + width); // west
            });
        }
        Geometry pieces = ring.difference(OverlayNGRobust.union(F.buildGeometry(cuts)));
        AffineTransformation place = AffineTransformation.rotationInstance(r.nextDouble() * Math.PI)
                .translate(385_000 + r.nextDouble() * 1000, 6_672_000 + r.nextDouble() * 1000);
        List<MapFeature> members = new ArrayList<>();
        for (int i = 0; i < pieces.getNumGeometries(); i++) {
            members.add(MapFeature.of("m" + i, place.transform(pieces.getGeometryN(i))));
        }
        double outside = 0.5 + r.nextDouble() * 2.5;
        double inside = r.nextDouble() * 2;
        Geometry block = place.transform(rect(-depth - outside, -depth - outside, w + depth + outside,
                h + depth + outside).difference(rect(inside, inside, w - inside, h - inside)));
        assertThat(members).hasSize(gates);
        CourtyardGatesTest.Sweep s = CourtyardGatesTest.keepsItsCourtyard("seed " + seed, members,
                MapFeature.of("B", block), 0.01);
        assertThat(CourtyardGatesTest.holeCountChanges(s)).as("seed " + seed).isEqualTo(1);
        assertThat(s.shapes().get(0).getNumGeometries()).isEqualTo(gates);
    }

    private static Polygon rect(double x0, double y0, double x1, double y1) {
        return F.createPolygon(new Coordinate[] {new Coordinate(x0, y0), new Coordinate(x1, y0),
            new Coordinate(x1, y1), new Coordinate(x0, y1), new Coordinate(x0, y0)});
    }
}
