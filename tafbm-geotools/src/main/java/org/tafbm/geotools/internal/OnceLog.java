package org.tafbm.geotools.internal;

import java.util.logging.Level;
import java.util.logging.Logger;

/**
 * Logs a message at most once per key (a feature id, or a schema-level problem), remembering a bounded number of
 * keys: a long-running GeoServer renders the same bad feature on every map, and one log line per feature is
 * enough. When more keys than the bound have been seen, the least recently logged ones may log again.
 * Thread-safe. Not API.
 */
public final class OnceLog {
    /** The logger of the plugin: {@code org.tafbm.geotools}. */
    public static final String LOGGER_NAME = "org.tafbm.geotools";

    private final Logger logger;
    private final BoundedCache<String, Boolean> seen;

    /** @param capacity how many keys are remembered */
    public OnceLog(Logger logger, int capacity) {
        this.logger = logger;
        this.seen = new BoundedCache<>(capacity);
    }

    /** The logger messages go to. */
    public Logger logger() {
        return logger;
    }

    /** Logs {@code message} at {@code level} unless {@code key} was logged before; true if it logged. */
    public boolean log(String key, Level level, String message) {
        if (!logger.isLoggable(level)) {
            return false;
        }
        if (!seen.putIfAbsent(key, Boolean.TRUE)) {
            return false;
        }
        logger.log(level, message);
        return true;
    }

    /** Forgets every key (tests). */
    public void clear() {
        seen.clear();
    }
}
