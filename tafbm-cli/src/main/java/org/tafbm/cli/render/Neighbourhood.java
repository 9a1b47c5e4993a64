package org.tafbm.cli.render;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.List;
import org.locationtech.jts.geom.Coordinate;

/**
 * Picks a neighbourhood: the building whose {@code count - 1} nearest neighbours (by envelope centre) lie
 * closest, and those neighbours; so a demo shows a compact cluster of buildings next to each other. Brute force
 * (n² distances), meant for the few hundred pairs of a demo. Deterministic: ties go to the earlier building.
 */
public final class Neighbourhood {
    private Neighbourhood() {
    }

    /**
     * @param count how many buildings to pick (all of them when there are fewer)
     * @return the picked buildings in their input order
     * @throws IllegalArgumentException if count is not positive
     */
    public static List<Building> pick(List<Building> buildings, int count) {
        if (count <= 0) {
            throw new IllegalArgumentException("count must be positive, not " + count);
        }
        int n = buildings.size();
        if (n <= count) {
            return List.copyOf(buildings);
        }
        Coordinate[] c = new Coordinate[n];
        for (int i = 0; i < n; i++) {
            c[i] = buildings.get(i).extent().centre();
        }
        int best = -1;
        double bestRadius = Double.POSITIVE_INFINITY;
        double[] d = new double[n];
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < n; j++) {
                d[j] = c[i].distance(c[j]);
            }
            double[] sorted = d.clone();
            Arrays.sort(sorted);
            double radius = sorted[count - 1];
            if (radius < bestRadius) {
                bestRadius = radius;
                best = i;
            }
        }
        final int centre = best;
        Integer[] order = new Integer[n];
        for (int j = 0; j < n; j++) {
            order[j] = j;
        }
        Arrays.sort(order, Comparator.comparingDouble((Integer j) -> c[centre].distance(c[j])).thenComparing(j -> j));
        List<Integer> chosen = new ArrayList<>(Arrays.asList(order).subList(0, count));
        chosen.sort(Integer::compare);
        List<Building> out = new ArrayList<>(count);
        for (int j : chosen) {
            out.add(buildings.get(j));
        }
        return out;
    }
}
