/** The turning angle function of a polygon ring (section 3.2 of Li, Li &amp; Xie 2017; eq. 3 and 4). */
package org.tafbm.turning;
