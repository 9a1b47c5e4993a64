package org.tafbm.geotools;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CyclicBarrier;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import org.locationtech.jts.geom.Geometry;

/** The thread-safety harness of the rendering tests: eight threads render at once and must get one thread's answer. */
final class ParallelRenders {
    /** A render at scale index i: the drawn geometries by feature id. */
    interface Render {
        Map<String, Geometry> at(int i) throws Exception;
    }

    private ParallelRenders() {
    }

    /**
     * Eight threads, released together, each render {@code rounds} scales (thread t starts at index t) and every
     * geometry is compared exactly with {@code expected} at that index.
     *
     * @return the number of geometries compared
     */
    static int eightThreads(List<Map<String, Geometry>> expected, double[] scales, int rounds, Render render,
            long timeoutSeconds) throws Exception {
        ExecutorService pool = Executors.newFixedThreadPool(8);
        CyclicBarrier start = new CyclicBarrier(8);
        try {
            List<Future<Integer>> results = new ArrayList<>();
            for (int t = 0; t < 8; t++) {
                int thread = t;
                results.add(pool.submit(() -> {
                    start.await(30, TimeUnit.SECONDS);
                    int checked = 0;
                    for (int round = 0; round < rounds; round++) {
                        int i = (thread + round) % scales.length;
                        Map<String, Geometry> got = render.at(i);
                        assertThat(got.keySet()).containsExactlyElementsOf(expected.get(i).keySet());
                        for (Map.Entry<String, Geometry> e : got.entrySet()) {
                            assertThat(e.getValue().equalsExact(expected.get(i).get(e.getKey())))
                                    .as("%s at 1:%s on thread %d", e.getKey(), scales[i], thread).isTrue();
                            checked++;
                        }
                    }
                    return checked;
                }));
            }
            int total = 0;
            for (Future<Integer> f : results) {
                total += f.get(timeoutSeconds, TimeUnit.SECONDS);
            }
            return total;
        } finally {
            pool.shutdownNow();
        }
    }
}
