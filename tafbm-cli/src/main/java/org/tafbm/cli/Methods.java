package org.tafbm.cli;

import java.util.ArrayList;
import java.util.Collections;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.function.Function;
import org.tafbm.morph.LinearMorpher;
import org.tafbm.morph.MorphStrategy;
import org.tafbm.morph.TafbmMorpher;
import org.tafbm.morph.TafbmOptions;

/**
 * The morph methods the command line offers, by their {@code --method} names. Adding one is one line in the
 * static block.
 */
final class Methods {
    private static final Map<String, Function<TafbmOptions, MorphStrategy>> REGISTRY =
            Collections.synchronizedMap(new LinkedHashMap<>());

    static {
        REGISTRY.put("tafbm", TafbmMorpher::new);
        REGISTRY.put("linear", options -> new LinearMorpher());
    }

    private Methods() {
    }

    /**
     * Adds a method under a new name (for tests that need a strategy which misbehaves, and for embedding).
     *
     * @throws IllegalArgumentException if the name is taken
     */
    static synchronized void register(String name, Function<TafbmOptions, MorphStrategy> factory) {
        String key = name.toLowerCase(Locale.ROOT);
        if (REGISTRY.containsKey(key)) {
            throw new IllegalArgumentException("method '" + name + "' is already registered");
        }
        REGISTRY.put(key, factory);
    }

    /** The names, in the order they were registered. */
    static synchronized List<String> names() {
        return Collections.unmodifiableList(new ArrayList<>(REGISTRY.keySet()));
    }

    static boolean usesTafbmOptions(String name) {
        return "tafbm".equals(name.toLowerCase(Locale.ROOT));
    }

    /**
     * The strategy of that name.
     *
     * @throws CliException for a name not in this build
     */
    static MorphStrategy create(String name, TafbmOptions options) {
        Function<TafbmOptions, MorphStrategy> f = REGISTRY.get(name.toLowerCase(Locale.ROOT));
        if (f == null) {
            throw new CliException("method '" + name + "' is not available in this build (available: "
                    + String.join(", ", REGISTRY.keySet()) + ")", 2);
        }
        return f.apply(options);
    }

    /** For picocli's ${COMPLETION-CANDIDATES}. */
    static final class Names implements Iterable<String> {
        @Override
        public Iterator<String> iterator() {
            return names().iterator();
        }
    }
}
