<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="Goalkeeper.LeaveGoal" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="BallInGoal">
 <graphics><position x="3560.0" y="170.0"/></graphics>
 <name><value>predicate.BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInGoal">
 <graphics><position x="3678.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInCloseGoal">
 <graphics><position x="2280.0" y="170.0"/></graphics>
 <name><value>predicate.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInCloseGoal">
 <graphics><position x="2433.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInPenaltyArea">
 <graphics><position x="2614.0" y="170.0"/></graphics>
 <name><value>predicate.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInPenaltyArea">
 <graphics><position x="2781.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInOffGoal">
 <graphics><position x="1682.0" y="170.0"/></graphics>
 <name><value>predicate.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInOffGoal">
 <graphics><position x="1821.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInGoal">
 <graphics><position x="1446.0" y="170.0"/></graphics>
 <name><value>predicate.GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInGoal">
 <graphics><position x="1550.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInCloseGoal">
 <graphics><position x="1140.0" y="170.0"/></graphics>
 <name><value>predicate.GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInCloseGoal">
 <graphics><position x="1279.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInPenaltyArea">
 <graphics><position x="806.0" y="170.0"/></graphics>
 <name><value>predicate.GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInPenaltyArea">
 <graphics><position x="959.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInOffGoal">
 <graphics><position x="528.0" y="170.0"/></graphics>
 <name><value>predicate.GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInOffGoal">
 <graphics><position x="653.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallMoving2Goal">
 <graphics><position x="2976.0" y="170.0"/></graphics>
 <name><value>predicate.BallMoving2Goal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallMoving2Goal">
 <graphics><position x="3129.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_BallMoving2Goal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallStopped">
 <graphics><position x="1808.0" y="830.0"/></graphics>
 <name><value>predicate.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallStopped">
 <graphics><position x="1933.0" y="830.0"/></graphics>
 <name><value>predicate.NOT_BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKClose2Ball">
 <graphics><position x="968.0" y="830.0"/></graphics>
 <name><value>predicate.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKClose2Ball">
 <graphics><position x="1100.0" y="830.0"/></graphics>
 <name><value>predicate.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKHasBall">
 <graphics><position x="628.0" y="1160.0"/></graphics>
 <name><value>predicate.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKHasBall">
 <graphics><position x="739.0" y="1160.0"/></graphics>
 <name><value>predicate.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInPosition">
 <graphics><position x="1988.0" y="170.0"/></graphics>
 <name><value>predicate.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInPosition">
 <graphics><position x="2120.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStopped">
 <graphics><position x="3310.0" y="170.0"/></graphics>
 <name><value>predicate.GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKStopped">
 <graphics><position x="3421.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GameStart">
 <graphics><position x="3824.0" y="170.0"/></graphics>
 <name><value>predicate.GameStart</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GameStart">
 <graphics><position x="3935.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_GameStart</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GameOver">
 <graphics><position x="4074.0" y="170.0"/></graphics>
 <name><value>predicate.GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GameOver">
 <graphics><position x="4178.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKSeeBall">
 <graphics><position x="1260.0" y="830.0"/></graphics>
 <name><value>predicate.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKSeeBall">
 <graphics><position x="1371.0" y="830.0"/></graphics>
 <name><value>predicate.NOT_GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CloseTheShotAngle">
 <graphics><position x="7139.0" y="610.0"/></graphics>
 <name><value>action.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.KickBall">
 <graphics><position x="6510.0" y="940.0"/></graphics>
 <name><value>action.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CatchBall">
 <graphics><position x="6900.0" y="940.0"/></graphics>
 <name><value>action.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.LeaveGoal">
 <graphics><position x="6160.0" y="60.0"/></graphics>
 <name><value>task.LeaveGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.begin">
 <graphics><position x="6500.0" y="60.0"/></graphics>
 <name><value>LeaveGoal.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="plan.done">
 <graphics><position x="6160.0" y="1710.0"/></graphics>
 <name><value>plan.done</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.end">
 <graphics><position x="6840.0" y="1490.0"/></graphics>
 <name><value>LeaveGoal.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.loop">
 <graphics><position x="6860.0" y="1270.0"/></graphics>
 <name><value>LeaveGoal.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.when.NOT_GKClose2Ball.held">
 <graphics><position x="6860.0" y="390.0"/></graphics>
 <name><value>LeaveGoal.when.NOT_GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.CloseTheShotAngle.running">
 <graphics><position x="6846.0" y="610.0"/></graphics>
 <name><value>LeaveGoal.CloseTheShotAngle.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.when.GKClose2Ball.held">
 <graphics><position x="6380.0" y="390.0"/></graphics>
 <name><value>LeaveGoal.when.GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickOrCatch.T1.taken">
 <graphics><position x="6320.0" y="610.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T1.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickBall.running">
 <graphics><position x="6280.0" y="940.0"/></graphics>
 <name><value>LeaveGoal.KickBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickOrCatch.T2.taken">
 <graphics><position x="6578.0" y="610.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T2.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.CatchBall.running">
 <graphics><position x="6663.0" y="940.0"/></graphics>
 <name><value>LeaveGoal.CatchBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<transition id="OpponentAttacks">
 <graphics><position x="2860.0" y="280.0"/></graphics>
 <name><value>OpponentAttacks</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.25</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentShoots">
 <graphics><position x="3368.0" y="280.0"/></graphics>
 <name><value>OpponentShoots</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.4</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallReachesCloseGoal">
 <graphics><position x="3806.0" y="280.0"/></graphics>
 <name><value>BallReachesCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallEntersGoal">
 <graphics><position x="3660.0" y="280.0"/></graphics>
 <name><value>BallEntersGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallClearedFromCloseGoal">
 <graphics><position x="4189.0" y="280.0"/></graphics>
 <name><value>BallClearedFromCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallLeavesPenaltyArea">
 <graphics><position x="3173.0" y="280.0"/></graphics>
 <name><value>BallLeavesPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BlockedBallLosesSpeed">
 <graphics><position x="3994.0" y="280.0"/></graphics>
 <name><value>BlockedBallLosesSpeed</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>5.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentRecoversBall">
 <graphics><position x="1648.0" y="940.0"/></graphics>
 <name><value>OpponentRecoversBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.35</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CaughtBallStops">
 <graphics><position x="68.0" y="280.0"/></graphics>
 <name><value>CaughtBallStops</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInGoal">
 <graphics><position x="1855.0" y="280.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal">
 <graphics><position x="2497.0" y="280.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInOffGoal">
 <graphics><position x="1171.0" y="280.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInGoal">
 <graphics><position x="2183.0" y="280.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea">
 <graphics><position x="808.0" y="280.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInOffGoal">
 <graphics><position x="1520.0" y="280.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKLeavesPosition">
 <graphics><position x="3013.0" y="280.0"/></graphics>
 <name><value>GKLeavesPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallMovesAwayFromGK">
 <graphics><position x="1322.0" y="940.0"/></graphics>
 <name><value>BallMovesAwayFromGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.3</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKStartsMoving">
 <graphics><position x="3514.0" y="280.0"/></graphics>
 <name><value>GKStartsMoving</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>4.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GameEnds">
 <graphics><position x="4405.0" y="280.0"/></graphics>
 <name><value>GameEnds</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.000833</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKLosesSightOfBall">
 <graphics><position x="1148.0" y="940.0"/></graphics>
 <name><value>GKLosesSightOfBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.0167</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKSeesBallAgain">
 <graphics><position x="1836.0" y="940.0"/></graphics>
 <name><value>GKSeesBallAgain</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CloseTheShotAngle.GKClose2Ball">
 <graphics><position x="4969.0" y="720.0"/></graphics>
 <name><value>CloseTheShotAngle.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CloseTheShotAngle.BallStopped">
 <graphics><position x="5829.0" y="720.0"/></graphics>
 <name><value>CloseTheShotAngle.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.9</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="KickBall.NOT_GKHasBall">
 <graphics><position x="4589.0" y="1050.0"/></graphics>
 <name><value>KickBall.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CatchBall.GKHasBall">
 <graphics><position x="5029.0" y="1050.0"/></graphics>
 <name><value>CatchBall.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.when.NOT_GKClose2Ball">
 <graphics><position x="6820.0" y="280.0"/></graphics>
 <name><value>LeaveGoal.when.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.CloseTheShotAngle">
 <graphics><position x="6860.0" y="500.0"/></graphics>
 <name><value>LeaveGoal.start.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CloseTheShotAngle">
 <graphics><position x="6769.0" y="720.0"/></graphics>
 <name><value>LeaveGoal.stop.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.when.GKClose2Ball">
 <graphics><position x="7085.0" y="280.0"/></graphics>
 <name><value>LeaveGoal.when.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.KickOrCatch.T1">
 <graphics><position x="6320.0" y="500.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T1</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.KickBall">
 <graphics><position x="6320.0" y="720.0"/></graphics>
 <name><value>LeaveGoal.start.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.KickBall">
 <graphics><position x="6556.0" y="1050.0"/></graphics>
 <name><value>LeaveGoal.stop.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.KickOrCatch.T2">
 <graphics><position x="6536.0" y="500.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.CatchBall">
 <graphics><position x="6546.0" y="720.0"/></graphics>
 <name><value>LeaveGoal.start.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CatchBall">
 <graphics><position x="6340.0" y="1050.0"/></graphics>
 <name><value>LeaveGoal.stop.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CatchBall_2">
 <graphics><position x="6980.0" y="1050.0"/></graphics>
 <name><value>LeaveGoal.stop.CatchBall#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.loop.exit">
 <graphics><position x="6840.0" y="1380.0"/></graphics>
 <name><value>LeaveGoal.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.loop.again">
 <graphics><position x="7140.0" y="1380.0"/></graphics>
 <name><value>LeaveGoal.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.finish">
 <graphics><position x="6160.0" y="1600.0"/></graphics>
 <name><value>LeaveGoal.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<arc id="NOT_GKHasBall to OpponentAttacks" source="NOT_GKHasBall" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="754.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="751.6" y="1152.0" curvePoint="false"/>
 <arcpath id="002" x="1085.0" y="1096.0" curvePoint="false"/>
 <arcpath id="003" x="1085.0" y="1042.0" curvePoint="false"/>
 <arcpath id="004" x="1085.0" y="986.0" curvePoint="false"/>
 <arcpath id="005" x="1085.0" y="932.0" curvePoint="false"/>
 <arcpath id="006" x="1507.0" y="876.0" curvePoint="false"/>
 <arcpath id="007" x="1507.0" y="822.0" curvePoint="false"/>
 <arcpath id="008" x="1145.0" y="766.0" curvePoint="false"/>
 <arcpath id="009" x="1145.0" y="712.0" curvePoint="false"/>
 <arcpath id="010" x="1175.0" y="656.0" curvePoint="false"/>
 <arcpath id="011" x="1175.0" y="602.0" curvePoint="false"/>
 <arcpath id="012" x="1205.0" y="546.0" curvePoint="false"/>
 <arcpath id="013" x="1205.0" y="492.0" curvePoint="false"/>
 <arcpath id="014" x="1235.0" y="436.0" curvePoint="false"/>
 <arcpath id="015" x="1235.0" y="382.0" curvePoint="false"/>
 <arcpath id="016" x="2875.0" y="326.0" curvePoint="false"/>
 <arcpath id="017" x="2875.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to OpponentAttacks" source="NOT_BallInPenaltyArea" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2796.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2787.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2884.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2875.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInOffGoal to OpponentAttacks" source="BallInOffGoal" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1697.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1694.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2866.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2875.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to NOT_GKHasBall" source="OpponentAttacks" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2875.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2875.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1235.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1235.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="1205.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="1205.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="1175.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="1175.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="1145.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="1145.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="1507.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="1507.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="1085.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="1085.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="1085.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="1085.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="751.6" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="754.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to BallInPenaltyArea" source="OpponentAttacks" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2875.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2878.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2627.285714285714" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2629.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to NOT_BallInOffGoal" source="OpponentAttacks" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2875.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2872.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1833.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1836.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to OpponentShoots" source="BallInPenaltyArea" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2629.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2634.1428571428573" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3377.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3383.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to OpponentShoots" source="NOT_BallStopped" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1948.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1939.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="1345.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="1345.0" y="712.0" curvePoint="false"/>
 <arcpath id="004" x="1345.0" y="656.0" curvePoint="false"/>
 <arcpath id="005" x="1345.0" y="602.0" curvePoint="false"/>
 <arcpath id="006" x="1345.0" y="546.0" curvePoint="false"/>
 <arcpath id="007" x="1345.0" y="492.0" curvePoint="false"/>
 <arcpath id="008" x="1455.0" y="436.0" curvePoint="false"/>
 <arcpath id="009" x="1455.0" y="382.0" curvePoint="false"/>
 <arcpath id="010" x="1455.0" y="330.0" curvePoint="false"/>
 <arcpath id="011" x="3380.0" y="330.0" curvePoint="false"/>
 <arcpath id="012" x="3380.0" y="326.0" curvePoint="false"/>
 <arcpath id="013" x="3383.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to OpponentShoots" source="NOT_GKHasBall" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="754.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="749.2" y="1152.0" curvePoint="false"/>
 <arcpath id="002" x="1045.0" y="1096.0" curvePoint="false"/>
 <arcpath id="003" x="1045.0" y="1042.0" curvePoint="false"/>
 <arcpath id="004" x="1045.0" y="986.0" curvePoint="false"/>
 <arcpath id="005" x="1045.0" y="932.0" curvePoint="false"/>
 <arcpath id="006" x="1517.0" y="876.0" curvePoint="false"/>
 <arcpath id="007" x="1517.0" y="822.0" curvePoint="false"/>
 <arcpath id="008" x="1218.3333333333335" y="766.0" curvePoint="false"/>
 <arcpath id="009" x="1218.3333333333335" y="712.0" curvePoint="false"/>
 <arcpath id="010" x="1305.0" y="656.0" curvePoint="false"/>
 <arcpath id="011" x="1305.0" y="602.0" curvePoint="false"/>
 <arcpath id="012" x="1391.6666666666665" y="546.0" curvePoint="false"/>
 <arcpath id="013" x="1391.6666666666665" y="492.0" curvePoint="false"/>
 <arcpath id="014" x="1478.3333333333335" y="436.0" curvePoint="false"/>
 <arcpath id="015" x="1478.3333333333335" y="382.0" curvePoint="false"/>
 <arcpath id="016" x="1478.3333333333335" y="334.0" curvePoint="false"/>
 <arcpath id="017" x="3386.0" y="334.0" curvePoint="false"/>
 <arcpath id="018" x="3386.0" y="326.0" curvePoint="false"/>
 <arcpath id="019" x="3383.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to OpponentShoots" source="NOT_BallMoving2Goal" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3144.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3144.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3389.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3383.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to BallInPenaltyArea" source="OpponentShoots" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3383.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3377.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2634.1428571428573" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2629.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to NOT_BallStopped" source="OpponentShoots" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3383.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3380.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="3380.0" y="330.0" curvePoint="false"/>
 <arcpath id="003" x="1455.0" y="330.0" curvePoint="false"/>
 <arcpath id="004" x="1455.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="1455.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="1345.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="1345.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="1345.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="1345.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="1345.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="1345.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="1939.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="1948.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to NOT_GKHasBall" source="OpponentShoots" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3383.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3386.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="3386.0" y="334.0" curvePoint="false"/>
 <arcpath id="003" x="1478.3333333333335" y="334.0" curvePoint="false"/>
 <arcpath id="004" x="1478.3333333333335" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="1478.3333333333335" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="1391.6666666666665" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="1391.6666666666665" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="1305.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="1305.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="1218.3333333333335" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="1218.3333333333335" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="1517.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="1517.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="1045.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="1045.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="1045.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="1045.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="749.2" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="754.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to BallMoving2Goal" source="OpponentShoots" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3383.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3383.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2983.8" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2991.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BallReachesCloseGoal" source="BallMoving2Goal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2991.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2998.2" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3833.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3821.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallReachesCloseGoal" source="NOT_BallStopped" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1948.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1951.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="1965.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="1965.0" y="712.0" curvePoint="false"/>
 <arcpath id="004" x="1965.0" y="656.0" curvePoint="false"/>
 <arcpath id="005" x="1965.0" y="602.0" curvePoint="false"/>
 <arcpath id="006" x="1965.0" y="546.0" curvePoint="false"/>
 <arcpath id="007" x="1965.0" y="492.0" curvePoint="false"/>
 <arcpath id="008" x="1885.0" y="436.0" curvePoint="false"/>
 <arcpath id="009" x="1885.0" y="382.0" curvePoint="false"/>
 <arcpath id="010" x="3824.0" y="326.0" curvePoint="false"/>
 <arcpath id="011" x="3821.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallReachesCloseGoal" source="NOT_GKHasBall" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="754.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="761.2" y="1152.0" curvePoint="false"/>
 <arcpath id="002" x="1965.0" y="1096.0" curvePoint="false"/>
 <arcpath id="003" x="1965.0" y="1042.0" curvePoint="false"/>
 <arcpath id="004" x="1996.0" y="986.0" curvePoint="false"/>
 <arcpath id="005" x="1996.0" y="932.0" curvePoint="false"/>
 <arcpath id="006" x="2093.0" y="876.0" curvePoint="false"/>
 <arcpath id="007" x="2093.0" y="822.0" curvePoint="false"/>
 <arcpath id="008" x="1915.0" y="766.0" curvePoint="false"/>
 <arcpath id="009" x="1915.0" y="712.0" curvePoint="false"/>
 <arcpath id="010" x="1885.0" y="656.0" curvePoint="false"/>
 <arcpath id="011" x="1885.0" y="602.0" curvePoint="false"/>
 <arcpath id="012" x="1858.3333333333335" y="546.0" curvePoint="false"/>
 <arcpath id="013" x="1858.3333333333335" y="492.0" curvePoint="false"/>
 <arcpath id="014" x="1831.6666666666665" y="436.0" curvePoint="false"/>
 <arcpath id="015" x="1831.6666666666665" y="382.0" curvePoint="false"/>
 <arcpath id="016" x="3818.0" y="326.0" curvePoint="false"/>
 <arcpath id="017" x="3821.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInCloseGoal to BallReachesCloseGoal" source="NOT_BallInCloseGoal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2448.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2448.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3815.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3821.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallReachesCloseGoal" source="BallInPenaltyArea" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2629.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2637.5714285714284" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3821.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3821.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to BallMoving2Goal" source="BallReachesCloseGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3821.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3833.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2998.2" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2991.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_BallStopped" source="BallReachesCloseGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3821.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3824.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1885.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1885.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="1965.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="1965.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="1965.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="1965.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="1965.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="1965.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="1951.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="1948.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_GKHasBall" source="BallReachesCloseGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3821.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3818.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1831.6666666666665" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1831.6666666666665" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="1858.3333333333335" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="1858.3333333333335" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="1885.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="1885.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="1915.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="1915.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="2093.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="2093.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="1996.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="1996.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="1965.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="1965.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="761.2" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="754.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to BallInCloseGoal" source="BallReachesCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3821.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3809.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2302.2" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2295.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_BallInPenaltyArea" source="BallReachesCloseGoal" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3821.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3827.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2799.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2796.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BallEntersGoal" source="BallMoving2Goal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2991.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2993.4" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3675.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3675.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallEntersGoal" source="NOT_BallStopped" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1948.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1945.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="1765.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="1765.0" y="712.0" curvePoint="false"/>
 <arcpath id="004" x="1765.0" y="656.0" curvePoint="false"/>
 <arcpath id="005" x="1765.0" y="602.0" curvePoint="false"/>
 <arcpath id="006" x="1765.0" y="546.0" curvePoint="false"/>
 <arcpath id="007" x="1765.0" y="492.0" curvePoint="false"/>
 <arcpath id="008" x="1705.0" y="436.0" curvePoint="false"/>
 <arcpath id="009" x="1705.0" y="382.0" curvePoint="false"/>
 <arcpath id="010" x="3678.0" y="326.0" curvePoint="false"/>
 <arcpath id="011" x="3675.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallEntersGoal" source="NOT_GKHasBall" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="754.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="756.4" y="1152.0" curvePoint="false"/>
 <arcpath id="002" x="1605.0" y="1096.0" curvePoint="false"/>
 <arcpath id="003" x="1605.0" y="1042.0" curvePoint="false"/>
 <arcpath id="004" x="1605.0" y="986.0" curvePoint="false"/>
 <arcpath id="005" x="1605.0" y="932.0" curvePoint="false"/>
 <arcpath id="006" x="1611.6666666666665" y="876.0" curvePoint="false"/>
 <arcpath id="007" x="1611.6666666666665" y="822.0" curvePoint="false"/>
 <arcpath id="008" x="1618.3333333333335" y="766.0" curvePoint="false"/>
 <arcpath id="009" x="1618.3333333333335" y="712.0" curvePoint="false"/>
 <arcpath id="010" x="1625.0" y="656.0" curvePoint="false"/>
 <arcpath id="011" x="1625.0" y="602.0" curvePoint="false"/>
 <arcpath id="012" x="1631.6666666666665" y="546.0" curvePoint="false"/>
 <arcpath id="013" x="1631.6666666666665" y="492.0" curvePoint="false"/>
 <arcpath id="014" x="1638.3333333333335" y="436.0" curvePoint="false"/>
 <arcpath id="015" x="1638.3333333333335" y="382.0" curvePoint="false"/>
 <arcpath id="016" x="3672.0" y="326.0" curvePoint="false"/>
 <arcpath id="017" x="3675.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInGoal to BallEntersGoal" source="NOT_BallInGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3693.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3693.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3687.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3675.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallEntersGoal" source="BallInCloseGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2295.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2297.4" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3663.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3675.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to BallMoving2Goal" source="BallEntersGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3675.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3675.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2993.4" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2991.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_BallStopped" source="BallEntersGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3675.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3678.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1705.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1705.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="1765.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="1765.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="1765.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="1765.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="1765.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="1765.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="1945.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="1948.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_GKHasBall" source="BallEntersGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3675.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3672.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1638.3333333333335" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1638.3333333333335" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="1631.6666666666665" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="1631.6666666666665" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="1625.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="1625.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="1618.3333333333335" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="1618.3333333333335" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="1611.6666666666665" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="1611.6666666666665" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="1605.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="1605.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="1605.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="1605.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="756.4" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="754.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to BallInGoal" source="BallEntersGoal" target="BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3675.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3681.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="3575.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="3575.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_BallInCloseGoal" source="BallEntersGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3675.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3669.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2442.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2448.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to BallClearedFromCloseGoal" source="NOT_BallMoving2Goal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3144.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3156.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="4216.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="4204.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallClearedFromCloseGoal" source="NOT_GKHasBall" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="754.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="758.8" y="1152.0" curvePoint="false"/>
 <arcpath id="002" x="1865.0" y="1096.0" curvePoint="false"/>
 <arcpath id="003" x="1865.0" y="1042.0" curvePoint="false"/>
 <arcpath id="004" x="1986.0" y="986.0" curvePoint="false"/>
 <arcpath id="005" x="1986.0" y="932.0" curvePoint="false"/>
 <arcpath id="006" x="2083.0" y="876.0" curvePoint="false"/>
 <arcpath id="007" x="2083.0" y="822.0" curvePoint="false"/>
 <arcpath id="008" x="1905.0" y="766.0" curvePoint="false"/>
 <arcpath id="009" x="1905.0" y="712.0" curvePoint="false"/>
 <arcpath id="010" x="1925.0" y="656.0" curvePoint="false"/>
 <arcpath id="011" x="1925.0" y="602.0" curvePoint="false"/>
 <arcpath id="012" x="1945.0" y="546.0" curvePoint="false"/>
 <arcpath id="013" x="1945.0" y="492.0" curvePoint="false"/>
 <arcpath id="014" x="1965.0" y="436.0" curvePoint="false"/>
 <arcpath id="015" x="1965.0" y="382.0" curvePoint="false"/>
 <arcpath id="016" x="4204.0" y="326.0" curvePoint="false"/>
 <arcpath id="017" x="4204.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallClearedFromCloseGoal" source="NOT_BallInPenaltyArea" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2796.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2805.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="4210.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="4204.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallClearedFromCloseGoal" source="BallInCloseGoal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2295.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2307.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="4192.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="4204.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_BallMoving2Goal" source="BallClearedFromCloseGoal" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4204.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="4216.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="3156.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="3144.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_GKHasBall" source="BallClearedFromCloseGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4204.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="4204.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1965.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1965.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="1945.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="1945.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="1925.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="1925.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="1905.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="1905.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="2083.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="2083.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="1986.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="1986.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="1865.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="1865.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="758.8" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="754.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to BallInPenaltyArea" source="BallClearedFromCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4204.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="4204.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2641.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2629.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_BallInCloseGoal" source="BallClearedFromCloseGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4204.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="4198.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2454.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2448.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to BallLeavesPenaltyArea" source="NOT_BallMoving2Goal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3144.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3138.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3200.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3188.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallLeavesPenaltyArea" source="NOT_GKHasBall" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="754.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="754.0" y="1152.0" curvePoint="false"/>
 <arcpath id="002" x="1565.0" y="1096.0" curvePoint="false"/>
 <arcpath id="003" x="1565.0" y="1042.0" curvePoint="false"/>
 <arcpath id="004" x="1565.0" y="986.0" curvePoint="false"/>
 <arcpath id="005" x="1565.0" y="932.0" curvePoint="false"/>
 <arcpath id="006" x="1538.3333333333335" y="876.0" curvePoint="false"/>
 <arcpath id="007" x="1538.3333333333335" y="822.0" curvePoint="false"/>
 <arcpath id="008" x="1511.6666666666665" y="766.0" curvePoint="false"/>
 <arcpath id="009" x="1511.6666666666665" y="712.0" curvePoint="false"/>
 <arcpath id="010" x="1485.0" y="656.0" curvePoint="false"/>
 <arcpath id="011" x="1485.0" y="602.0" curvePoint="false"/>
 <arcpath id="012" x="1458.3333333333335" y="546.0" curvePoint="false"/>
 <arcpath id="013" x="1458.3333333333335" y="492.0" curvePoint="false"/>
 <arcpath id="014" x="1431.6666666666665" y="436.0" curvePoint="false"/>
 <arcpath id="015" x="1431.6666666666665" y="382.0" curvePoint="false"/>
 <arcpath id="016" x="3188.0" y="326.0" curvePoint="false"/>
 <arcpath id="017" x="3188.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to BallLeavesPenaltyArea" source="NOT_BallInOffGoal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1836.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1839.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3182.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3188.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallLeavesPenaltyArea" source="BallInPenaltyArea" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2629.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2630.714285714286" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3188.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3188.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_BallMoving2Goal" source="BallLeavesPenaltyArea" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3188.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3200.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="3138.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="3144.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_GKHasBall" source="BallLeavesPenaltyArea" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3188.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3188.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1431.6666666666665" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1431.6666666666665" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="1458.3333333333335" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="1458.3333333333335" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="1485.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="1485.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="1511.6666666666665" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="1511.6666666666665" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="1538.3333333333335" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="1538.3333333333335" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="1565.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="1565.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="1565.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="1565.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="754.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="754.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to BallInOffGoal" source="BallLeavesPenaltyArea" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3188.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3176.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1700.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1697.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_BallInPenaltyArea" source="BallLeavesPenaltyArea" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3188.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3194.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2793.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2796.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallStopped to BlockedBallLosesSpeed" source="BallStopped" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1823.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1820.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="65.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="65.0" y="712.0" curvePoint="false"/>
 <arcpath id="004" x="65.0" y="656.0" curvePoint="false"/>
 <arcpath id="005" x="65.0" y="602.0" curvePoint="false"/>
 <arcpath id="006" x="65.0" y="546.0" curvePoint="false"/>
 <arcpath id="007" x="65.0" y="492.0" curvePoint="false"/>
 <arcpath id="008" x="65.0" y="436.0" curvePoint="false"/>
 <arcpath id="009" x="65.0" y="382.0" curvePoint="false"/>
 <arcpath id="010" x="4009.0" y="326.0" curvePoint="false"/>
 <arcpath id="011" x="4009.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BlockedBallLosesSpeed" source="BallMoving2Goal" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2991.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3003.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="4006.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="4009.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BlockedBallLosesSpeed to BallStopped" source="BlockedBallLosesSpeed" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4009.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="4009.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="65.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="65.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="65.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="65.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="65.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="65.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="65.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="65.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="1820.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="1823.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BlockedBallLosesSpeed to NOT_BallMoving2Goal" source="BlockedBallLosesSpeed" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4009.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="4012.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="3150.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="3144.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to OpponentRecoversBall" source="NOT_GKHasBall" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="754.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="742.0" y="1152.0" curvePoint="false"/>
 <arcpath id="002" x="758.3333333333333" y="1096.0" curvePoint="false"/>
 <arcpath id="003" x="758.3333333333333" y="1042.0" curvePoint="false"/>
 <arcpath id="004" x="1663.0" y="986.0" curvePoint="false"/>
 <arcpath id="005" x="1663.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="BallStopped to OpponentRecoversBall" source="BallStopped" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1823.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1823.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="1660.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="1663.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="OpponentRecoversBall to NOT_GKHasBall" source="OpponentRecoversBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1663.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1663.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="758.3333333333333" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="758.3333333333333" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="742.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="754.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="OpponentRecoversBall to NOT_BallStopped" source="OpponentRecoversBall" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1663.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1666.0" y="932.0" curvePoint="false"/>
 <arcpath id="002" x="1951.0" y="876.0" curvePoint="false"/>
 <arcpath id="003" x="1948.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to CaughtBallStops" source="GKHasBall" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="643.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="634.0" y="1152.0" curvePoint="false"/>
 <arcpath id="002" x="65.0" y="1096.0" curvePoint="false"/>
 <arcpath id="003" x="65.0" y="1042.0" curvePoint="false"/>
 <arcpath id="004" x="65.0" y="986.0" curvePoint="false"/>
 <arcpath id="005" x="65.0" y="932.0" curvePoint="false"/>
 <arcpath id="006" x="65.0" y="876.0" curvePoint="false"/>
 <arcpath id="007" x="65.0" y="822.0" curvePoint="false"/>
 <arcpath id="008" x="75.0" y="766.0" curvePoint="false"/>
 <arcpath id="009" x="75.0" y="712.0" curvePoint="false"/>
 <arcpath id="010" x="75.0" y="656.0" curvePoint="false"/>
 <arcpath id="011" x="75.0" y="602.0" curvePoint="false"/>
 <arcpath id="012" x="75.0" y="546.0" curvePoint="false"/>
 <arcpath id="013" x="75.0" y="492.0" curvePoint="false"/>
 <arcpath id="014" x="75.0" y="436.0" curvePoint="false"/>
 <arcpath id="015" x="75.0" y="382.0" curvePoint="false"/>
 <arcpath id="016" x="83.0" y="326.0" curvePoint="false"/>
 <arcpath id="017" x="83.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to CaughtBallStops" source="BallMoving2Goal" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2991.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2979.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="80.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="CaughtBallStops to GKHasBall" source="CaughtBallStops" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="83.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="75.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="75.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="75.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="75.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="75.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="75.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="75.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="75.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="65.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="65.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="65.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="65.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="65.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="65.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="634.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="643.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="CaughtBallStops to NOT_BallMoving2Goal" source="CaughtBallStops" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="86.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="3132.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="3144.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="983.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="986.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="1185.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="1185.0" y="712.0" curvePoint="false"/>
 <arcpath id="004" x="1185.0" y="656.0" curvePoint="false"/>
 <arcpath id="005" x="1185.0" y="602.0" curvePoint="false"/>
 <arcpath id="006" x="1185.0" y="546.0" curvePoint="false"/>
 <arcpath id="007" x="1185.0" y="492.0" curvePoint="false"/>
 <arcpath id="008" x="1085.0" y="436.0" curvePoint="false"/>
 <arcpath id="009" x="1085.0" y="382.0" curvePoint="false"/>
 <arcpath id="010" x="1870.0" y="326.0" curvePoint="false"/>
 <arcpath id="011" x="1870.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2629.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2620.4285714285716" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1882.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1870.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="974.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="977.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1864.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1870.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKInGoal to GKFollowsBallToPenaltyArea.from_GKInGoal" source="GKInGoal" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1461.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1458.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1870.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1870.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1870.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1870.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1085.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1085.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="1185.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="1185.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="1185.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="1185.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="1185.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="1185.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="986.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="983.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1870.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1882.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2620.4285714285716" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2629.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1870.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1858.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="824.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="821.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to NOT_GKInGoal" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1870.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1876.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1559.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1565.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="983.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="974.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="885.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="885.0" y="712.0" curvePoint="false"/>
 <arcpath id="004" x="885.0" y="656.0" curvePoint="false"/>
 <arcpath id="005" x="885.0" y="602.0" curvePoint="false"/>
 <arcpath id="006" x="885.0" y="546.0" curvePoint="false"/>
 <arcpath id="007" x="885.0" y="492.0" curvePoint="false"/>
 <arcpath id="008" x="1035.0" y="436.0" curvePoint="false"/>
 <arcpath id="009" x="1035.0" y="382.0" curvePoint="false"/>
 <arcpath id="010" x="2512.0" y="326.0" curvePoint="false"/>
 <arcpath id="011" x="2512.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2629.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2623.8571428571427" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2524.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2512.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="974.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="983.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2506.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2512.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKInCloseGoal to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="GKInCloseGoal" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1155.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1164.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2512.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2512.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2512.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2512.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1035.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1035.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="885.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="885.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="885.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="885.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="885.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="885.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="974.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="983.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2512.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2524.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2623.8571428571427" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2629.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2512.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2500.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="830.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="821.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to NOT_GKInCloseGoal" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="NOT_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2512.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2518.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1303.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1294.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="983.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="983.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="1155.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="1155.0" y="712.0" curvePoint="false"/>
 <arcpath id="004" x="1145.0" y="656.0" curvePoint="false"/>
 <arcpath id="005" x="1145.0" y="602.0" curvePoint="false"/>
 <arcpath id="006" x="1145.0" y="546.0" curvePoint="false"/>
 <arcpath id="007" x="1145.0" y="492.0" curvePoint="false"/>
 <arcpath id="008" x="1015.0" y="436.0" curvePoint="false"/>
 <arcpath id="009" x="1015.0" y="382.0" curvePoint="false"/>
 <arcpath id="010" x="1186.0" y="326.0" curvePoint="false"/>
 <arcpath id="011" x="1186.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2629.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2617.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1198.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1186.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="974.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="971.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1192.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1186.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKInOffGoal to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="GKInOffGoal" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="543.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="540.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1174.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1186.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1186.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1186.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1015.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1015.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="1145.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="1145.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="1145.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="1145.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="1155.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="1155.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="983.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="983.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1186.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1198.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2617.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2629.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1186.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1186.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="818.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="821.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to NOT_GKInOffGoal" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1186.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1180.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="665.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="668.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInGoal" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="983.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="971.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="745.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="745.0" y="712.0" curvePoint="false"/>
 <arcpath id="004" x="685.0" y="656.0" curvePoint="false"/>
 <arcpath id="005" x="685.0" y="602.0" curvePoint="false"/>
 <arcpath id="006" x="625.0" y="546.0" curvePoint="false"/>
 <arcpath id="007" x="625.0" y="492.0" curvePoint="false"/>
 <arcpath id="008" x="885.0" y="436.0" curvePoint="false"/>
 <arcpath id="009" x="885.0" y="382.0" curvePoint="false"/>
 <arcpath id="010" x="2198.0" y="326.0" curvePoint="false"/>
 <arcpath id="011" x="2198.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2295.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2292.6" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2210.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2198.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1294.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1297.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2192.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2198.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKInGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="GKInGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1461.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1464.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2198.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2198.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2198.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2198.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="885.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="885.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="625.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="625.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="685.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="685.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="745.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="745.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="971.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="983.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2198.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2210.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2292.6" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2295.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2198.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2186.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1158.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1155.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to NOT_GKInGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2198.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2204.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1565.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1565.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="983.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="977.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="945.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="945.0" y="712.0" curvePoint="false"/>
 <arcpath id="004" x="945.0" y="656.0" curvePoint="false"/>
 <arcpath id="005" x="945.0" y="602.0" curvePoint="false"/>
 <arcpath id="006" x="945.0" y="546.0" curvePoint="false"/>
 <arcpath id="007" x="945.0" y="492.0" curvePoint="false"/>
 <arcpath id="008" x="875.0" y="436.0" curvePoint="false"/>
 <arcpath id="009" x="875.0" y="382.0" curvePoint="false"/>
 <arcpath id="010" x="823.0" y="326.0" curvePoint="false"/>
 <arcpath id="011" x="823.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2295.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2283.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="835.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="823.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1294.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1285.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="829.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="823.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKInPenaltyArea to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="GKInPenaltyArea" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="821.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="812.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="811.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="823.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="823.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="823.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="875.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="875.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="945.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="945.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="945.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="945.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="945.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="945.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="977.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="983.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="823.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="835.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2283.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2295.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="823.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="823.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1146.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1155.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to NOT_GKInPenaltyArea" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="NOT_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="823.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="817.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="965.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="974.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="983.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="980.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="1059.2857142857142" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="1059.2857142857142" y="712.0" curvePoint="false"/>
 <arcpath id="004" x="1030.7142857142858" y="656.0" curvePoint="false"/>
 <arcpath id="005" x="1030.7142857142858" y="602.0" curvePoint="false"/>
 <arcpath id="006" x="1002.1428571428571" y="546.0" curvePoint="false"/>
 <arcpath id="007" x="1002.1428571428571" y="492.0" curvePoint="false"/>
 <arcpath id="008" x="973.5714285714287" y="436.0" curvePoint="false"/>
 <arcpath id="009" x="973.5714285714287" y="382.0" curvePoint="false"/>
 <arcpath id="010" x="1535.0" y="326.0" curvePoint="false"/>
 <arcpath id="011" x="1535.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2295.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2287.8" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1547.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1535.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1294.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1291.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1541.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1535.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKInOffGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="GKInOffGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="543.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="546.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1523.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1535.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1535.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1535.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="973.5714285714287" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="973.5714285714287" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="1002.1428571428571" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="1002.1428571428571" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="1030.7142857142858" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="1030.7142857142858" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="1059.2857142857142" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="1059.2857142857142" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="980.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="983.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1535.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1547.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2287.8" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2295.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1535.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1535.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1152.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1155.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to NOT_GKInOffGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1535.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1529.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="671.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="668.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to GKLeavesPosition" source="NOT_GKInGoal" target="GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1565.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1571.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3022.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3028.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to GKLeavesPosition" source="GKInPosition" target="GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2003.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2003.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3028.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3028.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKLeavesPosition to NOT_GKInGoal" source="GKLeavesPosition" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3028.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3022.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1571.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1565.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKLeavesPosition to NOT_GKInPosition" source="GKLeavesPosition" target="NOT_GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3028.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3034.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2135.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2135.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallMovesAwayFromGK" source="NOT_GKHasBall" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="754.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="746.8" y="1152.0" curvePoint="false"/>
 <arcpath id="002" x="940.0" y="1096.0" curvePoint="false"/>
 <arcpath id="003" x="940.0" y="1042.0" curvePoint="false"/>
 <arcpath id="004" x="1337.0" y="986.0" curvePoint="false"/>
 <arcpath id="005" x="1337.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallMovesAwayFromGK" source="NOT_BallStopped" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1948.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1945.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="1343.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="1337.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to BallMovesAwayFromGK" source="GKClose2Ball" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="983.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="986.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="1331.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="1337.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_GKHasBall" source="BallMovesAwayFromGK" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1337.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1337.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="940.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="940.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="746.8" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="754.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_BallStopped" source="BallMovesAwayFromGK" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1337.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1343.0" y="932.0" curvePoint="false"/>
 <arcpath id="002" x="1945.0" y="876.0" curvePoint="false"/>
 <arcpath id="003" x="1948.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_GKClose2Ball" source="BallMovesAwayFromGK" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1337.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1337.0" y="932.0" curvePoint="false"/>
 <arcpath id="002" x="1121.0" y="876.0" curvePoint="false"/>
 <arcpath id="003" x="1115.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to GKStartsMoving" source="BallMoving2Goal" target="GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2991.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2988.6" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3523.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3529.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKStopped to GKStartsMoving" source="GKStopped" target="GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3325.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3325.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3529.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3529.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKStartsMoving to BallMoving2Goal" source="GKStartsMoving" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3529.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3523.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2988.6" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2991.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKStartsMoving to NOT_GKStopped" source="GKStartsMoving" target="NOT_GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3529.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3535.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="3436.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="3436.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GameStart to GameEnds" source="GameStart" target="GameEnds"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3839.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3839.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="4414.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="4420.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GameOver to GameEnds" source="NOT_GameOver" target="GameEnds"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4193.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4193.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="4426.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="4420.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GameEnds to GameStart" source="GameEnds" target="GameStart"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4420.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="4414.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="3839.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="3839.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GameEnds to GameOver" source="GameEnds" target="GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4420.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="4420.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="4089.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="4089.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to GKLosesSightOfBall" source="NOT_GKHasBall" target="GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="754.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="744.4" y="1152.0" curvePoint="false"/>
 <arcpath id="002" x="911.6666666666665" y="1096.0" curvePoint="false"/>
 <arcpath id="003" x="911.6666666666665" y="1042.0" curvePoint="false"/>
 <arcpath id="004" x="1163.0" y="986.0" curvePoint="false"/>
 <arcpath id="005" x="1163.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to GKLosesSightOfBall" source="GKSeeBall" target="GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1275.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1278.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="1160.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="1163.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="GKLosesSightOfBall to NOT_GKHasBall" source="GKLosesSightOfBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1163.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1163.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="911.6666666666665" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="911.6666666666665" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="744.4" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="754.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="GKLosesSightOfBall to NOT_GKSeeBall" source="GKLosesSightOfBall" target="NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1163.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1166.0" y="932.0" curvePoint="false"/>
 <arcpath id="002" x="1383.0" y="876.0" curvePoint="false"/>
 <arcpath id="003" x="1386.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKSeeBall to GKSeesBallAgain" source="NOT_GKSeeBall" target="GKSeesBallAgain"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1386.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1389.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="1854.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="1851.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="GKSeesBallAgain to GKSeeBall" source="GKSeesBallAgain" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1851.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1848.0" y="932.0" curvePoint="false"/>
 <arcpath id="002" x="1284.0" y="876.0" curvePoint="false"/>
 <arcpath id="003" x="1275.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to CloseTheShotAngle.GKClose2Ball" source="action.CloseTheShotAngle" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7154.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="7148.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="4984.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="4984.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CloseTheShotAngle.GKClose2Ball" source="GKSeeBall" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1275.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1272.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="4990.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="4984.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to CloseTheShotAngle.GKClose2Ball" source="NOT_GKClose2Ball" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1115.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1112.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="4984.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="4984.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to action.CloseTheShotAngle" source="CloseTheShotAngle.GKClose2Ball" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4984.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="4984.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="7148.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="7154.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to GKSeeBall" source="CloseTheShotAngle.GKClose2Ball" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4984.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="4990.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="1272.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="1275.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to GKClose2Ball" source="CloseTheShotAngle.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4984.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="4978.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="989.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="983.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to CloseTheShotAngle.BallStopped" source="action.CloseTheShotAngle" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7154.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="7154.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="5844.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="5844.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CloseTheShotAngle.BallStopped" source="GKSeeBall" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1275.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1278.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="5838.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="5844.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to CloseTheShotAngle.BallStopped" source="NOT_BallStopped" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1948.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1957.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="5850.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="5844.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to action.CloseTheShotAngle" source="CloseTheShotAngle.BallStopped" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5844.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="5844.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="7154.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="7154.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to GKSeeBall" source="CloseTheShotAngle.BallStopped" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5844.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="5838.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="1278.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="1275.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to BallStopped" source="CloseTheShotAngle.BallStopped" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5844.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="5844.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="1826.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="1823.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="action.KickBall to KickBall.NOT_GKHasBall" source="action.KickBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6525.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="6522.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="4607.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="4604.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to KickBall.NOT_GKHasBall" source="GKSeeBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1275.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1266.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="265.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="265.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="4601.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="4604.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to KickBall.NOT_GKHasBall" source="GKHasBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="643.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="640.0" y="1152.0" curvePoint="false"/>
 <arcpath id="002" x="4601.0" y="1096.0" curvePoint="false"/>
 <arcpath id="003" x="4604.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to action.KickBall" source="KickBall.NOT_GKHasBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4604.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="4607.0" y="1042.0" curvePoint="false"/>
 <arcpath id="002" x="6522.0" y="986.0" curvePoint="false"/>
 <arcpath id="003" x="6525.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to GKSeeBall" source="KickBall.NOT_GKHasBall" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4604.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="4601.0" y="1042.0" curvePoint="false"/>
 <arcpath id="002" x="265.0" y="986.0" curvePoint="false"/>
 <arcpath id="003" x="265.0" y="932.0" curvePoint="false"/>
 <arcpath id="004" x="1266.0" y="876.0" curvePoint="false"/>
 <arcpath id="005" x="1275.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to NOT_GKHasBall" source="KickBall.NOT_GKHasBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4604.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="4607.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="763.6" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="754.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to CatchBall.GKHasBall" source="action.CatchBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6915.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="6909.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="5050.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="5044.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CatchBall.GKHasBall" source="GKSeeBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1275.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1272.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="580.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="580.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="5044.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="5044.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to CatchBall.GKHasBall" source="GKClose2Ball" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="983.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="980.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="285.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="285.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="5038.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="5044.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to CatchBall.GKHasBall" source="NOT_GKHasBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="754.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="766.0" y="1152.0" curvePoint="false"/>
 <arcpath id="002" x="5047.0" y="1096.0" curvePoint="false"/>
 <arcpath id="003" x="5044.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to action.CatchBall" source="CatchBall.GKHasBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5044.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="5050.0" y="1042.0" curvePoint="false"/>
 <arcpath id="002" x="6909.0" y="986.0" curvePoint="false"/>
 <arcpath id="003" x="6915.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKSeeBall" source="CatchBall.GKHasBall" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5044.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="5044.0" y="1042.0" curvePoint="false"/>
 <arcpath id="002" x="580.0" y="986.0" curvePoint="false"/>
 <arcpath id="003" x="580.0" y="932.0" curvePoint="false"/>
 <arcpath id="004" x="1272.0" y="876.0" curvePoint="false"/>
 <arcpath id="005" x="1275.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKClose2Ball" source="CatchBall.GKHasBall" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5044.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="5038.0" y="1042.0" curvePoint="false"/>
 <arcpath id="002" x="285.0" y="986.0" curvePoint="false"/>
 <arcpath id="003" x="285.0" y="932.0" curvePoint="false"/>
 <arcpath id="004" x="980.0" y="876.0" curvePoint="false"/>
 <arcpath id="005" x="983.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKHasBall" source="CatchBall.GKHasBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5044.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="5041.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="646.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="643.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.begin to LeaveGoal.when.NOT_GKClose2Ball" source="LeaveGoal.begin" target="LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6515.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="6509.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="6532.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="6532.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="6835.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="6835.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.when.NOT_GKClose2Ball" source="NOT_GKClose2Ball" target="LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1115.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1118.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="7038.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="7038.0" y="712.0" curvePoint="false"/>
 <arcpath id="004" x="7352.0" y="656.0" curvePoint="false"/>
 <arcpath id="005" x="7352.0" y="602.0" curvePoint="false"/>
 <arcpath id="006" x="7136.0" y="546.0" curvePoint="false"/>
 <arcpath id="007" x="7136.0" y="492.0" curvePoint="false"/>
 <arcpath id="008" x="7157.0" y="436.0" curvePoint="false"/>
 <arcpath id="009" x="7157.0" y="382.0" curvePoint="false"/>
 <arcpath id="010" x="6838.0" y="326.0" curvePoint="false"/>
 <arcpath id="011" x="6835.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball to LeaveGoal.when.NOT_GKClose2Ball.held" source="LeaveGoal.when.NOT_GKClose2Ball" target="LeaveGoal.when.NOT_GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6835.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="6832.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="6875.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="6875.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball to NOT_GKClose2Ball" source="LeaveGoal.when.NOT_GKClose2Ball" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6835.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="6838.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="7157.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="7157.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="7136.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="7136.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="7352.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="7352.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="7038.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="7038.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="1118.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="1115.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball.held to LeaveGoal.start.CloseTheShotAngle" source="LeaveGoal.when.NOT_GKClose2Ball.held" target="LeaveGoal.start.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6875.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="6875.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="6875.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="6875.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CloseTheShotAngle to action.CloseTheShotAngle" source="LeaveGoal.start.CloseTheShotAngle" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6875.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="6878.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="7154.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="7154.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CloseTheShotAngle to LeaveGoal.CloseTheShotAngle.running" source="LeaveGoal.start.CloseTheShotAngle" target="LeaveGoal.CloseTheShotAngle.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6875.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="6872.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="6861.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="6861.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to LeaveGoal.stop.CloseTheShotAngle" source="action.CloseTheShotAngle" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7154.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="7160.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="6787.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="6784.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CloseTheShotAngle.running to LeaveGoal.stop.CloseTheShotAngle" source="LeaveGoal.CloseTheShotAngle.running" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6861.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="6861.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="6781.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="6784.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to LeaveGoal.stop.CloseTheShotAngle" source="GKClose2Ball" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="983.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="995.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="6781.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="6784.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CloseTheShotAngle to LeaveGoal.loop" source="LeaveGoal.stop.CloseTheShotAngle" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6784.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="6787.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="6377.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="6377.0" y="876.0" curvePoint="false"/>
 <arcpath id="004" x="7057.0" y="932.0" curvePoint="false"/>
 <arcpath id="005" x="7057.0" y="986.0" curvePoint="false"/>
 <arcpath id="006" x="6762.0" y="1042.0" curvePoint="false"/>
 <arcpath id="007" x="6762.0" y="1096.0" curvePoint="false"/>
 <arcpath id="008" x="6737.0" y="1152.0" curvePoint="false"/>
 <arcpath id="009" x="6737.0" y="1206.0" curvePoint="false"/>
 <arcpath id="010" x="6878.0" y="1262.0" curvePoint="false"/>
 <arcpath id="011" x="6875.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CloseTheShotAngle to GKClose2Ball" source="LeaveGoal.stop.CloseTheShotAngle" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6784.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="6781.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="995.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="983.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.begin to LeaveGoal.when.GKClose2Ball" source="LeaveGoal.begin" target="LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6515.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="6515.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="6542.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="6542.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="7100.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="7100.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to LeaveGoal.when.GKClose2Ball" source="GKClose2Ball" target="LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="983.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="992.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="6533.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="6533.0" y="712.0" curvePoint="false"/>
 <arcpath id="004" x="6833.0" y="656.0" curvePoint="false"/>
 <arcpath id="005" x="6833.0" y="602.0" curvePoint="false"/>
 <arcpath id="006" x="6749.0" y="546.0" curvePoint="false"/>
 <arcpath id="007" x="6749.0" y="492.0" curvePoint="false"/>
 <arcpath id="008" x="6741.0" y="436.0" curvePoint="false"/>
 <arcpath id="009" x="6741.0" y="382.0" curvePoint="false"/>
 <arcpath id="010" x="7103.0" y="326.0" curvePoint="false"/>
 <arcpath id="011" x="7100.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball to LeaveGoal.when.GKClose2Ball.held" source="LeaveGoal.when.GKClose2Ball" target="LeaveGoal.when.GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7100.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="7097.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="6395.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="6395.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball to GKClose2Ball" source="LeaveGoal.when.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7100.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="7103.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="6741.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="6741.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="6749.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="6749.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="6833.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="6833.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="6533.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="6533.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="992.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="983.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball.held to LeaveGoal.KickOrCatch.T1" source="LeaveGoal.when.GKClose2Ball.held" target="LeaveGoal.KickOrCatch.T1"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6395.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="6392.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="6335.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="6335.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T1 to LeaveGoal.KickOrCatch.T1.taken" source="LeaveGoal.KickOrCatch.T1" target="LeaveGoal.KickOrCatch.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6335.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="6335.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="6335.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="6335.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T1.taken to LeaveGoal.start.KickBall" source="LeaveGoal.KickOrCatch.T1.taken" target="LeaveGoal.start.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6335.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="6335.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="6335.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="6335.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.KickBall to action.KickBall" source="LeaveGoal.start.KickBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6335.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="6332.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="6447.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="6447.0" y="876.0" curvePoint="false"/>
 <arcpath id="004" x="6525.0" y="932.0" curvePoint="false"/>
 <arcpath id="005" x="6525.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.KickBall to LeaveGoal.KickBall.running" source="LeaveGoal.start.KickBall" target="LeaveGoal.KickBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6335.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="6338.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="6457.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="6457.0" y="876.0" curvePoint="false"/>
 <arcpath id="004" x="6295.0" y="932.0" curvePoint="false"/>
 <arcpath id="005" x="6295.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="action.KickBall to LeaveGoal.stop.KickBall" source="action.KickBall" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6525.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="6528.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="6577.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="6571.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickBall.running to LeaveGoal.stop.KickBall" source="LeaveGoal.KickBall.running" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6295.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="6295.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="6571.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="6571.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.stop.KickBall" source="NOT_GKClose2Ball" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1115.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1115.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="845.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="845.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="6565.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="6571.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.KickBall to LeaveGoal.loop" source="LeaveGoal.stop.KickBall" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6571.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="6571.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="6617.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="6617.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="6872.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="6875.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.KickBall to NOT_GKClose2Ball" source="LeaveGoal.stop.KickBall" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6571.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="6565.0" y="1042.0" curvePoint="false"/>
 <arcpath id="002" x="845.0" y="986.0" curvePoint="false"/>
 <arcpath id="003" x="845.0" y="932.0" curvePoint="false"/>
 <arcpath id="004" x="1115.0" y="876.0" curvePoint="false"/>
 <arcpath id="005" x="1115.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball.held to LeaveGoal.KickOrCatch.T2" source="LeaveGoal.when.GKClose2Ball.held" target="LeaveGoal.KickOrCatch.T2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6395.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="6398.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="6551.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="6551.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T2 to LeaveGoal.KickOrCatch.T2.taken" source="LeaveGoal.KickOrCatch.T2" target="LeaveGoal.KickOrCatch.T2.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6551.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="6551.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="6593.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="6593.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T2.taken to LeaveGoal.start.CatchBall" source="LeaveGoal.KickOrCatch.T2.taken" target="LeaveGoal.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6593.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="6593.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="6561.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="6561.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CatchBall to action.CatchBall" source="LeaveGoal.start.CatchBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6561.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="6564.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="6487.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="6487.0" y="876.0" curvePoint="false"/>
 <arcpath id="004" x="6915.0" y="932.0" curvePoint="false"/>
 <arcpath id="005" x="6915.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CatchBall to LeaveGoal.CatchBall.running" source="LeaveGoal.start.CatchBall" target="LeaveGoal.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6561.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="6558.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="6467.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="6467.0" y="876.0" curvePoint="false"/>
 <arcpath id="004" x="6678.0" y="932.0" curvePoint="false"/>
 <arcpath id="005" x="6678.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to LeaveGoal.stop.CatchBall" source="action.CatchBall" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6915.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="6915.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="6358.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="6355.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CatchBall.running to LeaveGoal.stop.CatchBall" source="LeaveGoal.CatchBall.running" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6678.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="6675.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="6352.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="6355.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to LeaveGoal.stop.CatchBall" source="GKHasBall" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="643.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="652.0" y="1152.0" curvePoint="false"/>
 <arcpath id="002" x="6352.0" y="1096.0" curvePoint="false"/>
 <arcpath id="003" x="6355.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall to LeaveGoal.loop" source="LeaveGoal.stop.CatchBall" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6355.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="6358.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="6597.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="6597.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="6866.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="6875.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall to GKHasBall" source="LeaveGoal.stop.CatchBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6355.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="6352.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="652.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="643.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to LeaveGoal.stop.CatchBall_2" source="action.CatchBall" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6915.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="6921.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="7001.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="6995.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CatchBall.running to LeaveGoal.stop.CatchBall_2" source="LeaveGoal.CatchBall.running" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6678.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="6681.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="6995.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="6995.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.stop.CatchBall_2" source="NOT_GKClose2Ball" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1115.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1109.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="742.5" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="742.5" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="6989.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="6995.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall_2 to LeaveGoal.loop" source="LeaveGoal.stop.CatchBall_2" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6995.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="6995.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="6917.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="6917.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="6884.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="6875.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall_2 to NOT_GKClose2Ball" source="LeaveGoal.stop.CatchBall_2" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6995.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="6989.0" y="1042.0" curvePoint="false"/>
 <arcpath id="002" x="742.5" y="986.0" curvePoint="false"/>
 <arcpath id="003" x="742.5" y="932.0" curvePoint="false"/>
 <arcpath id="004" x="1109.0" y="876.0" curvePoint="false"/>
 <arcpath id="005" x="1115.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop to LeaveGoal.loop.exit" source="LeaveGoal.loop" target="LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6875.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="6872.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="6858.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="6855.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to LeaveGoal.loop.exit" source="GKHasBall" target="LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="643.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="643.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="637.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="637.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="6852.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="6855.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.exit to LeaveGoal.end" source="LeaveGoal.loop.exit" target="LeaveGoal.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6855.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="6855.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="6855.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="6855.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.exit to GKHasBall" source="LeaveGoal.loop.exit" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6855.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="6852.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="637.0" y="1316.0" curvePoint="false"/>
 <arcpath id="003" x="637.0" y="1262.0" curvePoint="false"/>
 <arcpath id="004" x="643.0" y="1206.0" curvePoint="false"/>
 <arcpath id="005" x="643.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop to LeaveGoal.loop.again" source="LeaveGoal.loop" target="LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6875.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="6878.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="7155.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="7155.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to LeaveGoal.loop.again" source="NOT_GKHasBall" target="LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="754.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="754.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="896.1111111111111" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="896.1111111111111" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="7149.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="7155.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.again to LeaveGoal.begin" source="LeaveGoal.loop.again" target="LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7155.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="7161.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="7362.0" y="1316.0" curvePoint="false"/>
 <arcpath id="003" x="7362.0" y="1262.0" curvePoint="false"/>
 <arcpath id="004" x="7362.0" y="1206.0" curvePoint="false"/>
 <arcpath id="005" x="7362.0" y="1152.0" curvePoint="false"/>
 <arcpath id="006" x="7362.0" y="1096.0" curvePoint="false"/>
 <arcpath id="007" x="7362.0" y="1042.0" curvePoint="false"/>
 <arcpath id="008" x="7362.0" y="986.0" curvePoint="false"/>
 <arcpath id="009" x="7362.0" y="932.0" curvePoint="false"/>
 <arcpath id="010" x="7362.0" y="876.0" curvePoint="false"/>
 <arcpath id="011" x="7362.0" y="822.0" curvePoint="false"/>
 <arcpath id="012" x="7362.0" y="766.0" curvePoint="false"/>
 <arcpath id="013" x="7362.0" y="712.0" curvePoint="false"/>
 <arcpath id="014" x="7362.0" y="656.0" curvePoint="false"/>
 <arcpath id="015" x="7362.0" y="602.0" curvePoint="false"/>
 <arcpath id="016" x="7362.0" y="546.0" curvePoint="false"/>
 <arcpath id="017" x="7362.0" y="492.0" curvePoint="false"/>
 <arcpath id="018" x="7362.0" y="436.0" curvePoint="false"/>
 <arcpath id="019" x="7362.0" y="382.0" curvePoint="false"/>
 <arcpath id="020" x="7362.0" y="326.0" curvePoint="false"/>
 <arcpath id="021" x="7362.0" y="272.0" curvePoint="false"/>
 <arcpath id="022" x="7362.0" y="216.0" curvePoint="false"/>
 <arcpath id="023" x="7362.0" y="162.0" curvePoint="false"/>
 <arcpath id="024" x="6521.0" y="106.0" curvePoint="false"/>
 <arcpath id="025" x="6515.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.again to NOT_GKHasBall" source="LeaveGoal.loop.again" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7155.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="7149.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="896.1111111111111" y="1316.0" curvePoint="false"/>
 <arcpath id="003" x="896.1111111111111" y="1262.0" curvePoint="false"/>
 <arcpath id="004" x="754.0" y="1206.0" curvePoint="false"/>
 <arcpath id="005" x="754.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.end to LeaveGoal.finish" source="LeaveGoal.end" target="LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6855.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="6855.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="6178.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="6175.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="task.LeaveGoal to LeaveGoal.finish" source="task.LeaveGoal" target="LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6175.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="6175.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="6157.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="6157.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="6157.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="6157.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="6157.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="6157.0" y="436.0" curvePoint="false"/>
 <arcpath id="008" x="6157.0" y="492.0" curvePoint="false"/>
 <arcpath id="009" x="6157.0" y="546.0" curvePoint="false"/>
 <arcpath id="010" x="6157.0" y="602.0" curvePoint="false"/>
 <arcpath id="011" x="6157.0" y="656.0" curvePoint="false"/>
 <arcpath id="012" x="6157.0" y="712.0" curvePoint="false"/>
 <arcpath id="013" x="6157.0" y="766.0" curvePoint="false"/>
 <arcpath id="014" x="6157.0" y="822.0" curvePoint="false"/>
 <arcpath id="015" x="6157.0" y="876.0" curvePoint="false"/>
 <arcpath id="016" x="6157.0" y="932.0" curvePoint="false"/>
 <arcpath id="017" x="6157.0" y="986.0" curvePoint="false"/>
 <arcpath id="018" x="6157.0" y="1042.0" curvePoint="false"/>
 <arcpath id="019" x="6157.0" y="1096.0" curvePoint="false"/>
 <arcpath id="020" x="6157.0" y="1152.0" curvePoint="false"/>
 <arcpath id="021" x="6157.0" y="1206.0" curvePoint="false"/>
 <arcpath id="022" x="6157.0" y="1262.0" curvePoint="false"/>
 <arcpath id="023" x="6157.0" y="1316.0" curvePoint="false"/>
 <arcpath id="024" x="6157.0" y="1372.0" curvePoint="false"/>
 <arcpath id="025" x="6157.0" y="1426.0" curvePoint="false"/>
 <arcpath id="026" x="6157.0" y="1482.0" curvePoint="false"/>
 <arcpath id="027" x="6157.0" y="1536.0" curvePoint="false"/>
 <arcpath id="028" x="6172.0" y="1592.0" curvePoint="false"/>
 <arcpath id="029" x="6175.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.finish to plan.done" source="LeaveGoal.finish" target="plan.done"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6175.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="6175.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="6175.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="6175.0" y="1725.0" curvePoint="false"/>
</arc>
</net>
</pnml>
