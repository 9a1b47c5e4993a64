/**
 * Local metric frames for geographic data: longitude/latitude degrees to metres about a point and back, so that
 * a morph, whose tolerances are lengths and whose turning angles need a conformal plane, can run on degrees.
 */
package org.tafbm.frame;
