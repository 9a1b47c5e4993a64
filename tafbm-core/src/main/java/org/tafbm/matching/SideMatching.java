package org.tafbm.matching;

import org.locationtech.jts.geom.Coordinate;

/**
 * The result of {@link SideMatcher}: a's ring split into N_b cyclically ordered subsets, subset j mapped to b's
 * side j (from b vertex j to j + 1), and each side of a classified as homogeneous (eq. 7) or heterogeneous
 * (eq. 8) against its b side.
 *
 * <p>Both rings are open and counter-clockwise, and both start at the matched start pair: b vertex 0 is matched
 * to a vertex 0. a's ring may hold extra vertices on its sides where a b vertex was matched to a point inside an
 * a side ({@link #isInserted(int)}); they split a side into collinear pieces that keep the side's direction.
 *
 * <p>Immutable.
 */
public final class SideMatching {
    private final Coordinate[] a;
    private final int[] aSource;
    private final boolean[] inserted;
    private final Coordinate[] b;
    private final int[] split;
    private final int[] subset;
    private final boolean[] homogeneous;
    private final double rotation;
    private final int startB;
    /** Per side of a (split points included), its length and its source side's direction. */
    private final double[] lengthA;
    private final double[] directionA;
    /** Per side of b, its length and direction. */
    private final double[] lengthB;
    private final double[] directionB;

    SideMatching(Coordinate[] a, int[] aSource, boolean[] inserted, Coordinate[] b, int startB, int[] split,
            int[] subset, boolean[] homogeneous, double rotation, double[][] sides) {
        this.lengthA = sides[0];
        this.directionA = sides[1];
        this.lengthB = sides[2];
        this.directionB = sides[3];
        this.rotation = rotation;
        this.startB = startB;
        this.a = a;
        this.aSource = aSource;
        this.inserted = inserted;
        this.b = b;
        this.split = split;
        this.subset = subset;
        this.homogeneous = homogeneous;
    }

    /**
     * The rotation from a to b (radians) that the classification allowed for: the difference of the rings'
     * dominant orientations for mostly rectilinear rings, else 0 ({@link SideMatcher#dominantRotation}).
     */
    public double rotation() {
        return rotation;
    }

    /**
     * The vertex of b as given to the matcher that is vertex 0 here (the start pair): vertex j here is its
     * j + startB.
     */
    public int startB() {
        return startB;
    }

    /** Number of vertices (= sides) of a, split points included. */
    public int sizeA() {
        return a.length;
    }

    /** Number of vertices (= sides) of b. */
    public int sizeB() {
        return b.length;
    }

    /** Vertex i of a (split points included), starting at the start pair. */
    public Coordinate vertexA(int i) {
        return a[i].copy();
    }

    /** Vertex j of b, starting at the start pair. */
    public Coordinate vertexB(int j) {
        return b[j].copy();
    }

    /** The side of the cleaned a ring (as given to the matcher) that side i of a lies on. */
    public int sourceSideA(int i) {
        return aSource[i];
    }

    /** Whether vertex i of a is a split point inserted inside a side of the original ring. */
    public boolean isInserted(int i) {
        return inserted[i];
    }

    /**
     * The vertex of a matched to b vertex j: subset j holds a's sides split(j) … split(j + 1) − 1, with
     * split(0) = 0 and split(N_b) = N_a. Consecutive equal values mean an empty subset: b side j has no
     * counterpart in a.
     */
    public int split(int j) {
        return j == b.length ? a.length : split[j];
    }

    /**
     * The length of a's side i, from vertex i to vertex i + 1 (mod {@link #sizeA()}): their distance, as
     * {@code vertexA(i).distance(vertexA(i + 1))} gives it.
     */
    public double lengthA(int i) {
        return lengthA[i];
    }

    /**
     * The direction (radians, as {@link Math#atan2} gives it) of the side of the original a ring that side i of a
     * lies on, from its start vertex to its end vertex: the pieces of one side share it, so they are exactly
     * parallel.
     */
    public double directionA(int i) {
        return directionA[i];
    }

    /** The length of b's side j, from vertex j to vertex j + 1 (mod {@link #sizeB()}), their distance. */
    public double lengthB(int j) {
        return lengthB[j];
    }

    /** The direction of b's side j, from vertex j to vertex j + 1 (radians, as {@link Math#atan2} gives it). */
    public double directionB(int j) {
        return directionB[j];
    }

    /** The b side (= subset) that a's side i belongs to. */
    public int subsetOf(int i) {
        return subset[i];
    }

    /** Whether a's side i is homogeneous with its b side (eq. 7); heterogeneous (eq. 8) otherwise. */
    public boolean isHomogeneous(int i) {
        return homogeneous[i];
    }
}
