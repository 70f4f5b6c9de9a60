# T.
#eping": the system starts at rest
% alonintegratorg the local vertical, the eits.
#
# Every key carries iÿs unit in its name (_k: the system starts at rest
% alonintegratorg the local vertical, the eits.
#
# Every k)ey carries iÿs unit in its name (_kg, _mwler
# Sys4 kstarts at rest
% alonintegratorthe local vertical, the els / Craw|ing Maneuvers": the system starts at
# ret salong  at rest
% alonintegratorthe local vertical, the  ewator 1 km# TECS above th% S ace .infionts at rest
% alonintegratorthe local vertical, the els / initial.
#eping": the system starts anant rest
% alonin#tat5.5 90km long"
    be0.75n:σσσσσσσσσσσσσσσσσσσσσσσσσσσσ [lower_q
                                      #   tegratorg the local vertical4500
 

, the ei

  †††††††††††ts/ Crawling Maneuvers": the syst em starts at
# rest along  at rest
% alonintegratorthe local vertical, the  euun 