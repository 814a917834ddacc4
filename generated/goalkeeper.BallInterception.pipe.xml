<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="Goalkeeper.BallInterception" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="BallInGoal">
 <graphics><position x="4722.0" y="170.0"/></graphics>
 <name><value>predicate.BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInGoal">
 <graphics><position x="4840.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInCloseGoal">
 <graphics><position x="4068.0" y="390.0"/></graphics>
 <name><value>predicate.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInCloseGoal">
 <graphics><position x="4221.0" y="390.0"/></graphics>
 <name><value>predicate.NOT_BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInPenaltyArea">
 <graphics><position x="3244.0" y="1600.0"/></graphics>
 <name><value>predicate.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInPenaltyArea">
 <graphics><position x="3411.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInOffGoal">
 <graphics><position x="4422.0" y="390.0"/></graphics>
 <name><value>predicate.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInOffGoal">
 <graphics><position x="4561.0" y="390.0"/></graphics>
 <name><value>predicate.NOT_BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInGoal">
 <graphics><position x="4768.0" y="1600.0"/></graphics>
 <name><value>predicate.GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInGoal">
 <graphics><position x="4872.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInCloseGoal">
 <graphics><position x="3666.0" y="1600.0"/></graphics>
 <name><value>predicate.GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInCloseGoal">
 <graphics><position x="3805.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInPenaltyArea">
 <graphics><position x="2588.0" y="1600.0"/></graphics>
 <name><value>predicate.GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInPenaltyArea">
 <graphics><position x="2741.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInOffGoal">
 <graphics><position x="1568.0" y="1600.0"/></graphics>
 <name><value>predicate.GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInOffGoal">
 <graphics><position x="1693.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallMoving2Goal">
 <graphics><position x="4388.0" y="170.0"/></graphics>
 <name><value>predicate.BallMoving2Goal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallMoving2Goal">
 <graphics><position x="4541.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_BallMoving2Goal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallStopped">
 <graphics><position x="5004.0" y="1600.0"/></graphics>
 <name><value>predicate.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallStopped">
 <graphics><position x="5129.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKClose2Ball">
 <graphics><position x="2922.0" y="1600.0"/></graphics>
 <name><value>predicate.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKClose2Ball">
 <graphics><position x="3054.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKHasBall">
 <graphics><position x="1328.0" y="1930.0"/></graphics>
 <name><value>predicate.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKHasBall">
 <graphics><position x="1439.0" y="1930.0"/></graphics>
 <name><value>predicate.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInPosition">
 <graphics><position x="1188.0" y="1600.0"/></graphics>
 <name><value>predicate.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInPosition">
 <graphics><position x="1320.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStopped">
 <graphics><position x="4986.0" y="170.0"/></graphics>
 <name><value>predicate.GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKStopped">
 <graphics><position x="5097.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GameStart">
 <graphics><position x="5236.0" y="170.0"/></graphics>
 <name><value>predicate.GameStart</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GameStart">
 <graphics><position x="5347.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_GameStart</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GameOver">
 <graphics><position x="5486.0" y="170.0"/></graphics>
 <name><value>predicate.GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GameOver">
 <graphics><position x="5590.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKSeeBall">
 <graphics><position x="2188.0" y="1600.0"/></graphics>
 <name><value>predicate.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKSeeBall">
 <graphics><position x="2299.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CloseTheShotAngle">
 <graphics><position x="12514.0" y="1380.0"/></graphics>
 <name><value>action.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.KickBall">
 <graphics><position x="11700.0" y="1710.0"/></graphics>
 <name><value>action.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CatchBall">
 <graphics><position x="11293.0" y="1710.0"/></graphics>
 <name><value>action.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.DefendOnGoalLine">
 <graphics><position x="12305.0" y="1380.0"/></graphics>
 <name><value>action.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Go2HomePosition">
 <graphics><position x="10593.0" y="940.0"/></graphics>
 <name><value>action.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.GoTowardsTheBall">
 <graphics><position x="12335.0" y="720.0"/></graphics>
 <name><value>action.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.BallInterception">
 <graphics><position x="9753.0" y="60.0"/></graphics>
 <name><value>task.BallInterception</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.begin">
 <graphics><position x="11993.0" y="60.0"/></graphics>
 <name><value>BallInterception.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="plan.done">
 <graphics><position x="9753.0" y="2920.0"/></graphics>
 <name><value>plan.done</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.end">
 <graphics><position x="11293.0" y="2700.0"/></graphics>
 <name><value>BallInterception.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.loop">
 <graphics><position x="11313.0" y="2480.0"/></graphics>
 <name><value>BallInterception.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInPenaltyArea.held">
 <graphics><position x="11633.0" y="500.0"/></graphics>
 <name><value>BallInterception.when.BallInPenaltyArea.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.T0.taken">
 <graphics><position x="11693.0" y="720.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T0.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.LeaveGoal">
 <graphics><position x="10073.0" y="940.0"/></graphics>
 <name><value>task.LeaveGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.begin">
 <graphics><position x="12073.0" y="940.0"/></graphics>
 <name><value>LeaveGoal.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.end">
 <graphics><position x="11253.0" y="2260.0"/></graphics>
 <name><value>LeaveGoal.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.loop">
 <graphics><position x="11416.333333333334" y="2040.0"/></graphics>
 <name><value>LeaveGoal.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.when.NOT_GKClose2Ball.held">
 <graphics><position x="11967.0" y="1160.0"/></graphics>
 <name><value>LeaveGoal.when.NOT_GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.CloseTheShotAngle.running">
 <graphics><position x="11653.0" y="1380.0"/></graphics>
 <name><value>LeaveGoal.CloseTheShotAngle.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.when.GKClose2Ball.held">
 <graphics><position x="11307.0" y="1160.0"/></graphics>
 <name><value>LeaveGoal.when.GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickOrCatch.T1.taken">
 <graphics><position x="11291.0" y="1380.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T1.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickBall.running">
 <graphics><position x="11873.0" y="1710.0"/></graphics>
 <name><value>LeaveGoal.KickBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickOrCatch.T2.taken">
 <graphics><position x="11033.0" y="1380.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T2.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.CatchBall.running">
 <graphics><position x="11453.0" y="1710.0"/></graphics>
 <name><value>LeaveGoal.CatchBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.T1.taken">
 <graphics><position x="11254.0" y="720.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T1.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running">
 <graphics><position x="11444.0" y="940.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.Back.taken">
 <graphics><position x="10933.0" y="720.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.Back.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.Go2HomePosition">
 <graphics><position x="11653.0" y="1160.0"/></graphics>
 <name><value>BallInterception.after.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.Go2HomePosition.running">
 <graphics><position x="11116.0" y="940.0"/></graphics>
 <name><value>BallInterception.Go2HomePosition.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running_2">
 <graphics><position x="11946.0" y="1380.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInCloseGoal.held">
 <graphics><position x="11989.0" y="500.0"/></graphics>
 <name><value>BallInterception.when.BallInCloseGoal.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.GoTowardsTheBall">
 <graphics><position x="10795.0" y="940.0"/></graphics>
 <name><value>BallInterception.after.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.GoTowardsTheBall.running">
 <graphics><position x="12000.0" y="720.0"/></graphics>
 <name><value>BallInterception.GoTowardsTheBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.CatchBall.running">
 <graphics><position x="10673.0" y="1160.0"/></graphics>
 <name><value>BallInterception.CatchBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInOffGoal.held">
 <graphics><position x="10453.0" y="500.0"/></graphics>
 <name><value>BallInterception.when.BallInOffGoal.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.Go2HomePosition_2">
 <graphics><position x="10959.0" y="1160.0"/></graphics>
 <name><value>BallInterception.after.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.Go2HomePosition.running_2">
 <graphics><position x="10153.0" y="720.0"/></graphics>
 <name><value>BallInterception.Go2HomePosition.running#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running_3">
 <graphics><position x="10253.0" y="1380.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<transition id="OpponentAttacks">
 <graphics><position x="3565.0" y="1710.0"/></graphics>
 <name><value>OpponentAttacks</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.25</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentShoots">
 <graphics><position x="3419.0" y="1710.0"/></graphics>
 <name><value>OpponentShoots</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.4</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallReachesCloseGoal">
 <graphics><position x="3231.0" y="1710.0"/></graphics>
 <name><value>BallReachesCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallEntersGoal">
 <graphics><position x="4488.0" y="500.0"/></graphics>
 <name><value>BallEntersGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallClearedFromCloseGoal">
 <graphics><position x="3948.0" y="500.0"/></graphics>
 <name><value>BallClearedFromCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallLeavesPenaltyArea">
 <graphics><position x="4174.0" y="500.0"/></graphics>
 <name><value>BallLeavesPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BlockedBallLosesSpeed">
 <graphics><position x="4808.0" y="280.0"/></graphics>
 <name><value>BlockedBallLosesSpeed</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>5.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentRecoversBall">
 <graphics><position x="4584.0" y="1710.0"/></graphics>
 <name><value>OpponentRecoversBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.35</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CaughtBallStops">
 <graphics><position x="108.0" y="280.0"/></graphics>
 <name><value>CaughtBallStops</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInGoal">
 <graphics><position x="4075.0" y="1710.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal">
 <graphics><position x="5086.0" y="1710.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInOffGoal">
 <graphics><position x="1008.0" y="1710.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInGoal">
 <graphics><position x="4772.0" y="1710.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea">
 <graphics><position x="2868.0" y="1710.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInOffGoal">
 <graphics><position x="1888.0" y="1710.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKLeavesPosition">
 <graphics><position x="1388.0" y="1710.0"/></graphics>
 <name><value>GKLeavesPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallMovesAwayFromGK">
 <graphics><position x="4403.0" y="1710.0"/></graphics>
 <name><value>BallMovesAwayFromGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.3</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKStartsMoving">
 <graphics><position x="5003.0" y="280.0"/></graphics>
 <name><value>GKStartsMoving</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>4.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GameEnds">
 <graphics><position x="5149.0" y="280.0"/></graphics>
 <name><value>GameEnds</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.000833</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKLosesSightOfBall">
 <graphics><position x="3901.0" y="1710.0"/></graphics>
 <name><value>GKLosesSightOfBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.0167</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKSeesBallAgain">
 <graphics><position x="3738.0" y="1710.0"/></graphics>
 <name><value>GKSeesBallAgain</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CloseTheShotAngle.GKClose2Ball">
 <graphics><position x="7814.0" y="1490.0"/></graphics>
 <name><value>CloseTheShotAngle.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CloseTheShotAngle.BallStopped">
 <graphics><position x="9422.0" y="1490.0"/></graphics>
 <name><value>CloseTheShotAngle.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.9</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="KickBall.NOT_GKHasBall">
 <graphics><position x="7023.0" y="1820.0"/></graphics>
 <name><value>KickBall.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CatchBall.GKHasBall">
 <graphics><position x="6842.0" y="1820.0"/></graphics>
 <name><value>CatchBall.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal">
 <graphics><position x="9062.0" y="1490.0"/></graphics>
 <name><value>DefendOnGoalLine.GKInGoal.from_GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea">
 <graphics><position x="8072.0" y="1490.0"/></graphics>
 <name><value>DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal">
 <graphics><position x="7462.0" y="1490.0"/></graphics>
 <name><value>DefendOnGoalLine.GKInGoal.from_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.BallStopped">
 <graphics><position x="8452.0" y="1490.0"/></graphics>
 <name><value>DefendOnGoalLine.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.6</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Go2HomePosition.GKInPosition">
 <graphics><position x="5802.0" y="1050.0"/></graphics>
 <name><value>Go2HomePosition.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GoTowardsTheBall.GKClose2Ball">
 <graphics><position x="7382.0" y="830.0"/></graphics>
 <name><value>GoTowardsTheBall.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.8</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInPenaltyArea">
 <graphics><position x="11853.0" y="280.0"/></graphics>
 <name><value>BallInterception.when.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.T0">
 <graphics><position x="11693.0" y="610.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T0</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.call.LeaveGoal">
 <graphics><position x="11693.0" y="830.0"/></graphics>
 <name><value>BallInterception.call.LeaveGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.when.NOT_GKClose2Ball">
 <graphics><position x="11953.0" y="1050.0"/></graphics>
 <name><value>LeaveGoal.when.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.CloseTheShotAngle">
 <graphics><position x="12034.0" y="1270.0"/></graphics>
 <name><value>LeaveGoal.start.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CloseTheShotAngle">
 <graphics><position x="11653.0" y="1490.0"/></graphics>
 <name><value>LeaveGoal.stop.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.when.GKClose2Ball">
 <graphics><position x="11553.0" y="1050.0"/></graphics>
 <name><value>LeaveGoal.when.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.KickOrCatch.T1">
 <graphics><position x="11453.0" y="1270.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T1</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.KickBall">
 <graphics><position x="11256.0" y="1490.0"/></graphics>
 <name><value>LeaveGoal.start.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.KickBall">
 <graphics><position x="11593.0" y="1820.0"/></graphics>
 <name><value>LeaveGoal.stop.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.KickOrCatch.T2">
 <graphics><position x="10833.0" y="1270.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.CatchBall">
 <graphics><position x="11033.0" y="1490.0"/></graphics>
 <name><value>LeaveGoal.start.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CatchBall">
 <graphics><position x="11178.0" y="1820.0"/></graphics>
 <name><value>LeaveGoal.stop.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CatchBall_2">
 <graphics><position x="11812.0" y="1820.0"/></graphics>
 <name><value>LeaveGoal.stop.CatchBall#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.loop.exit">
 <graphics><position x="11253.0" y="2150.0"/></graphics>
 <name><value>LeaveGoal.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.loop.again">
 <graphics><position x="12313.0" y="2150.0"/></graphics>
 <name><value>LeaveGoal.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.finish">
 <graphics><position x="11273.0" y="2370.0"/></graphics>
 <name><value>LeaveGoal.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.T1">
 <graphics><position x="11233.0" y="610.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T1</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine">
 <graphics><position x="11247.0" y="830.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine">
 <graphics><position x="12263.0" y="1490.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.Back">
 <graphics><position x="10933.0" y="610.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.Back</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.Go2HomePosition">
 <graphics><position x="10933.0" y="830.0"/></graphics>
 <name><value>BallInterception.start.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.Go2HomePosition">
 <graphics><position x="11216.0" y="1050.0"/></graphics>
 <name><value>BallInterception.stop.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine_2">
 <graphics><position x="11689.0" y="1270.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine_2">
 <graphics><position x="11935.0" y="1490.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInCloseGoal">
 <graphics><position x="12174.0" y="280.0"/></graphics>
 <name><value>BallInterception.when.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.GoTowardsTheBall">
 <graphics><position x="11958.0" y="610.0"/></graphics>
 <name><value>BallInterception.start.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.GoTowardsTheBall">
 <graphics><position x="11958.0" y="830.0"/></graphics>
 <name><value>BallInterception.stop.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.CatchBall">
 <graphics><position x="10934.0" y="1050.0"/></graphics>
 <name><value>BallInterception.start.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.CatchBall">
 <graphics><position x="10913.0" y="1820.0"/></graphics>
 <name><value>BallInterception.stop.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.CatchBall_2">
 <graphics><position x="12053.0" y="1820.0"/></graphics>
 <name><value>BallInterception.stop.CatchBall#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInOffGoal">
 <graphics><position x="12481.0" y="280.0"/></graphics>
 <name><value>BallInterception.when.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.Go2HomePosition_2">
 <graphics><position x="10453.0" y="610.0"/></graphics>
 <name><value>BallInterception.start.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.Go2HomePosition_2">
 <graphics><position x="10613.0" y="1050.0"/></graphics>
 <name><value>BallInterception.stop.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine_3">
 <graphics><position x="11049.0" y="1270.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine_3">
 <graphics><position x="10273.0" y="1490.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.loop.exit">
 <graphics><position x="11293.0" y="2590.0"/></graphics>
 <name><value>BallInterception.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.loop.again">
 <graphics><position x="11893.0" y="2590.0"/></graphics>
 <name><value>BallInterception.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.finish">
 <graphics><position x="9753.0" y="2810.0"/></graphics>
 <name><value>BallInterception.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<arc id="NOT_GKHasBall to OpponentAttacks" source="NOT_GKHasBall" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1454.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1449.2" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="1449.2" y="1870.0" curvePoint="false"/>
 <arcpath id="003" x="2889.0" y="1870.0" curvePoint="false"/>
 <arcpath id="004" x="2889.0" y="1866.0" curvePoint="false"/>
 <arcpath id="005" x="2889.0" y="1812.0" curvePoint="false"/>
 <arcpath id="006" x="3580.0" y="1756.0" curvePoint="false"/>
 <arcpath id="007" x="3580.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to OpponentAttacks" source="NOT_BallInPenaltyArea" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3426.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3429.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3577.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3580.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInOffGoal to OpponentAttacks" source="BallInOffGoal" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4437.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="4440.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="4396.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="4396.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="4278.333333333333" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="4278.333333333333" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="4265.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="4265.0" y="766.0" curvePoint="false"/>
 <arcpath id="008" x="4251.666666666667" y="822.0" curvePoint="false"/>
 <arcpath id="009" x="4251.666666666667" y="876.0" curvePoint="false"/>
 <arcpath id="010" x="4238.333333333333" y="932.0" curvePoint="false"/>
 <arcpath id="011" x="4238.333333333333" y="986.0" curvePoint="false"/>
 <arcpath id="012" x="4225.0" y="1042.0" curvePoint="false"/>
 <arcpath id="013" x="4225.0" y="1096.0" curvePoint="false"/>
 <arcpath id="014" x="4225.0" y="1152.0" curvePoint="false"/>
 <arcpath id="015" x="4225.0" y="1206.0" curvePoint="false"/>
 <arcpath id="016" x="4225.0" y="1262.0" curvePoint="false"/>
 <arcpath id="017" x="4225.0" y="1316.0" curvePoint="false"/>
 <arcpath id="018" x="4225.0" y="1372.0" curvePoint="false"/>
 <arcpath id="019" x="4225.0" y="1426.0" curvePoint="false"/>
 <arcpath id="020" x="4225.0" y="1482.0" curvePoint="false"/>
 <arcpath id="021" x="4225.0" y="1536.0" curvePoint="false"/>
 <arcpath id="022" x="3633.0" y="1592.0" curvePoint="false"/>
 <arcpath id="023" x="3633.0" y="1646.0" curvePoint="false"/>
 <arcpath id="024" x="3589.0" y="1702.0" curvePoint="false"/>
 <arcpath id="025" x="3580.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to NOT_GKHasBall" source="OpponentAttacks" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3580.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3580.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="2889.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="2889.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="2889.0" y="1870.0" curvePoint="false"/>
 <arcpath id="005" x="1449.2" y="1870.0" curvePoint="false"/>
 <arcpath id="006" x="1449.2" y="1922.0" curvePoint="false"/>
 <arcpath id="007" x="1454.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to BallInPenaltyArea" source="OpponentAttacks" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3580.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3571.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3261.4" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3259.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to NOT_BallInOffGoal" source="OpponentAttacks" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3580.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3583.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3623.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3623.0" y="1592.0" curvePoint="false"/>
 <arcpath id="004" x="4145.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="4145.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="4145.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="4145.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="4145.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="4145.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="4145.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="4145.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="4145.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="4145.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="3865.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="3865.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="3585.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="3585.0" y="822.0" curvePoint="false"/>
 <arcpath id="018" x="3305.0" y="766.0" curvePoint="false"/>
 <arcpath id="019" x="3305.0" y="712.0" curvePoint="false"/>
 <arcpath id="020" x="3025.0" y="656.0" curvePoint="false"/>
 <arcpath id="021" x="3025.0" y="602.0" curvePoint="false"/>
 <arcpath id="022" x="2745.0" y="546.0" curvePoint="false"/>
 <arcpath id="023" x="2745.0" y="492.0" curvePoint="false"/>
 <arcpath id="024" x="4576.0" y="436.0" curvePoint="false"/>
 <arcpath id="025" x="4576.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to OpponentShoots" source="BallInPenaltyArea" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3259.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3256.6" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3425.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3434.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to OpponentShoots" source="NOT_BallStopped" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5144.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="5141.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3443.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3434.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to OpponentShoots" source="NOT_GKHasBall" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1454.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1451.6" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="1451.6" y="1874.0" curvePoint="false"/>
 <arcpath id="003" x="2909.4444444444443" y="1874.0" curvePoint="false"/>
 <arcpath id="004" x="2909.4444444444443" y="1866.0" curvePoint="false"/>
 <arcpath id="005" x="2909.4444444444443" y="1812.0" curvePoint="false"/>
 <arcpath id="006" x="3434.0" y="1756.0" curvePoint="false"/>
 <arcpath id="007" x="3434.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to OpponentShoots" source="NOT_BallMoving2Goal" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4556.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4562.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3975.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3975.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="3985.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="3985.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="4161.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="4161.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="4005.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="4005.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="4015.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="4015.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="4025.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="4025.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="4028.333333333333" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="4028.333333333333" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="4025.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="4025.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="4025.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="4025.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="4025.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="4025.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="4025.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="4025.0" y="1426.0" curvePoint="false"/>
 <arcpath id="024" x="4025.0" y="1482.0" curvePoint="false"/>
 <arcpath id="025" x="4025.0" y="1536.0" curvePoint="false"/>
 <arcpath id="026" x="3603.0" y="1592.0" curvePoint="false"/>
 <arcpath id="027" x="3603.0" y="1646.0" curvePoint="false"/>
 <arcpath id="028" x="3431.0" y="1702.0" curvePoint="false"/>
 <arcpath id="029" x="3434.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to BallInPenaltyArea" source="OpponentShoots" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3434.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3425.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3256.6" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3259.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to NOT_BallStopped" source="OpponentShoots" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3434.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3443.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="5141.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="5144.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to NOT_GKHasBall" source="OpponentShoots" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3434.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3434.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="2909.4444444444443" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="2909.4444444444443" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="2909.4444444444443" y="1874.0" curvePoint="false"/>
 <arcpath id="005" x="1451.6" y="1874.0" curvePoint="false"/>
 <arcpath id="006" x="1451.6" y="1922.0" curvePoint="false"/>
 <arcpath id="007" x="1454.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to BallMoving2Goal" source="OpponentShoots" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3434.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3437.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3613.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3613.0" y="1592.0" curvePoint="false"/>
 <arcpath id="004" x="4065.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="4065.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="4065.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="4065.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="4065.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="4065.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="4065.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="4065.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="4065.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="4065.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="4065.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="4065.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="4065.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="4065.0" y="822.0" curvePoint="false"/>
 <arcpath id="018" x="4121.666666666667" y="766.0" curvePoint="false"/>
 <arcpath id="019" x="4121.666666666667" y="712.0" curvePoint="false"/>
 <arcpath id="020" x="4171.666666666667" y="656.0" curvePoint="false"/>
 <arcpath id="021" x="4171.666666666667" y="602.0" curvePoint="false"/>
 <arcpath id="022" x="4386.0" y="546.0" curvePoint="false"/>
 <arcpath id="023" x="4386.0" y="492.0" curvePoint="false"/>
 <arcpath id="024" x="4409.0" y="436.0" curvePoint="false"/>
 <arcpath id="025" x="4409.0" y="382.0" curvePoint="false"/>
 <arcpath id="026" x="4331.666666666667" y="326.0" curvePoint="false"/>
 <arcpath id="027" x="4331.666666666667" y="272.0" curvePoint="false"/>
 <arcpath id="028" x="4405.4" y="216.0" curvePoint="false"/>
 <arcpath id="029" x="4403.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BallReachesCloseGoal" source="BallMoving2Goal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4403.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4395.8" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="4048.333333333333" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="4048.333333333333" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="3711.666666666667" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="3711.666666666667" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="3375.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="3375.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="3038.333333333334" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="3038.333333333334" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="2701.666666666666" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="2701.666666666666" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="2365.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="2365.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="1925.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="1925.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="3045.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="3045.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="3045.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="3045.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="3045.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="3045.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="3045.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="3045.0" y="1426.0" curvePoint="false"/>
 <arcpath id="024" x="3045.0" y="1482.0" curvePoint="false"/>
 <arcpath id="025" x="3045.0" y="1536.0" curvePoint="false"/>
 <arcpath id="026" x="3221.0" y="1592.0" curvePoint="false"/>
 <arcpath id="027" x="3221.0" y="1646.0" curvePoint="false"/>
 <arcpath id="028" x="3238.8" y="1702.0" curvePoint="false"/>
 <arcpath id="029" x="3246.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallReachesCloseGoal" source="NOT_BallStopped" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5144.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="5135.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3258.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3246.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallReachesCloseGoal" source="NOT_GKHasBall" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1454.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1454.0" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="1454.0" y="1878.0" curvePoint="false"/>
 <arcpath id="003" x="2935.0" y="1878.0" curvePoint="false"/>
 <arcpath id="004" x="2935.0" y="1866.0" curvePoint="false"/>
 <arcpath id="005" x="2935.0" y="1812.0" curvePoint="false"/>
 <arcpath id="006" x="3246.0" y="1756.0" curvePoint="false"/>
 <arcpath id="007" x="3246.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInCloseGoal to BallReachesCloseGoal" source="NOT_BallInCloseGoal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4236.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="4236.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="4366.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="4366.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="4015.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="4015.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="3928.333333333333" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="3928.333333333333" y="766.0" curvePoint="false"/>
 <arcpath id="008" x="3838.333333333333" y="822.0" curvePoint="false"/>
 <arcpath id="009" x="3838.333333333333" y="876.0" curvePoint="false"/>
 <arcpath id="010" x="3751.666666666667" y="932.0" curvePoint="false"/>
 <arcpath id="011" x="3751.666666666667" y="986.0" curvePoint="false"/>
 <arcpath id="012" x="3665.0" y="1042.0" curvePoint="false"/>
 <arcpath id="013" x="3665.0" y="1096.0" curvePoint="false"/>
 <arcpath id="014" x="3665.0" y="1152.0" curvePoint="false"/>
 <arcpath id="015" x="3665.0" y="1206.0" curvePoint="false"/>
 <arcpath id="016" x="3665.0" y="1262.0" curvePoint="false"/>
 <arcpath id="017" x="3665.0" y="1316.0" curvePoint="false"/>
 <arcpath id="018" x="3665.0" y="1372.0" curvePoint="false"/>
 <arcpath id="019" x="3665.0" y="1426.0" curvePoint="false"/>
 <arcpath id="020" x="3665.0" y="1482.0" curvePoint="false"/>
 <arcpath id="021" x="3665.0" y="1536.0" curvePoint="false"/>
 <arcpath id="022" x="3231.0" y="1592.0" curvePoint="false"/>
 <arcpath id="023" x="3231.0" y="1646.0" curvePoint="false"/>
 <arcpath id="024" x="3243.6" y="1702.0" curvePoint="false"/>
 <arcpath id="025" x="3246.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallReachesCloseGoal" source="BallInPenaltyArea" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3259.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3251.8" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3248.4" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3246.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to BallMoving2Goal" source="BallReachesCloseGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3246.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3238.8" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3221.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3221.0" y="1592.0" curvePoint="false"/>
 <arcpath id="004" x="3045.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="3045.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="3045.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="3045.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="3045.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="3045.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="3045.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="3045.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="3045.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="3045.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="1925.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="1925.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="2365.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="2365.0" y="822.0" curvePoint="false"/>
 <arcpath id="018" x="2701.666666666666" y="766.0" curvePoint="false"/>
 <arcpath id="019" x="2701.666666666666" y="712.0" curvePoint="false"/>
 <arcpath id="020" x="3038.333333333334" y="656.0" curvePoint="false"/>
 <arcpath id="021" x="3038.333333333334" y="602.0" curvePoint="false"/>
 <arcpath id="022" x="3375.0" y="546.0" curvePoint="false"/>
 <arcpath id="023" x="3375.0" y="492.0" curvePoint="false"/>
 <arcpath id="024" x="3711.666666666667" y="436.0" curvePoint="false"/>
 <arcpath id="025" x="3711.666666666667" y="382.0" curvePoint="false"/>
 <arcpath id="026" x="4048.333333333333" y="326.0" curvePoint="false"/>
 <arcpath id="027" x="4048.333333333333" y="272.0" curvePoint="false"/>
 <arcpath id="028" x="4395.8" y="216.0" curvePoint="false"/>
 <arcpath id="029" x="4403.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_BallStopped" source="BallReachesCloseGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3246.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3258.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="5135.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="5144.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_GKHasBall" source="BallReachesCloseGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3246.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3246.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="2935.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="2935.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="2935.0" y="1878.0" curvePoint="false"/>
 <arcpath id="005" x="1454.0" y="1878.0" curvePoint="false"/>
 <arcpath id="006" x="1454.0" y="1922.0" curvePoint="false"/>
 <arcpath id="007" x="1454.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to BallInCloseGoal" source="BallReachesCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3246.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3234.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3211.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3211.0" y="1592.0" curvePoint="false"/>
 <arcpath id="004" x="3005.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="3005.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="3005.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="3005.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="3005.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="3005.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="3005.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="3005.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="3005.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="3005.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="3181.666666666667" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="3181.666666666667" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="3358.333333333333" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="3358.333333333333" y="822.0" curvePoint="false"/>
 <arcpath id="018" x="3535.0" y="766.0" curvePoint="false"/>
 <arcpath id="019" x="3535.0" y="712.0" curvePoint="false"/>
 <arcpath id="020" x="3711.666666666667" y="656.0" curvePoint="false"/>
 <arcpath id="021" x="3711.666666666667" y="602.0" curvePoint="false"/>
 <arcpath id="022" x="3888.333333333333" y="546.0" curvePoint="false"/>
 <arcpath id="023" x="3888.333333333333" y="492.0" curvePoint="false"/>
 <arcpath id="024" x="4080.6" y="436.0" curvePoint="false"/>
 <arcpath id="025" x="4083.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_BallInPenaltyArea" source="BallReachesCloseGoal" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3246.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3253.2" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3423.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3426.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BallEntersGoal" source="BallMoving2Goal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4403.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4400.6" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="4295.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="4295.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="4399.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="4399.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="4515.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="4503.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallEntersGoal" source="NOT_BallStopped" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5144.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="5138.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="4545.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="4545.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="4545.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="4545.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="4545.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="4545.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="4545.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="4545.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="4535.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="4535.0" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="4525.0" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="4525.0" y="932.0" curvePoint="false"/>
 <arcpath id="014" x="4515.0" y="876.0" curvePoint="false"/>
 <arcpath id="015" x="4515.0" y="822.0" curvePoint="false"/>
 <arcpath id="016" x="4505.0" y="766.0" curvePoint="false"/>
 <arcpath id="017" x="4505.0" y="712.0" curvePoint="false"/>
 <arcpath id="018" x="4495.0" y="656.0" curvePoint="false"/>
 <arcpath id="019" x="4495.0" y="602.0" curvePoint="false"/>
 <arcpath id="020" x="4506.0" y="546.0" curvePoint="false"/>
 <arcpath id="021" x="4503.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallEntersGoal" source="NOT_GKHasBall" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1454.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1456.4" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="3065.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="3065.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="3715.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="3715.0" y="1702.0" curvePoint="false"/>
 <arcpath id="006" x="3643.0" y="1646.0" curvePoint="false"/>
 <arcpath id="007" x="3643.0" y="1592.0" curvePoint="false"/>
 <arcpath id="008" x="4365.0" y="1536.0" curvePoint="false"/>
 <arcpath id="009" x="4365.0" y="1482.0" curvePoint="false"/>
 <arcpath id="010" x="4365.0" y="1426.0" curvePoint="false"/>
 <arcpath id="011" x="4365.0" y="1372.0" curvePoint="false"/>
 <arcpath id="012" x="4365.0" y="1316.0" curvePoint="false"/>
 <arcpath id="013" x="4365.0" y="1262.0" curvePoint="false"/>
 <arcpath id="014" x="4365.0" y="1206.0" curvePoint="false"/>
 <arcpath id="015" x="4365.0" y="1152.0" curvePoint="false"/>
 <arcpath id="016" x="4385.0" y="1096.0" curvePoint="false"/>
 <arcpath id="017" x="4385.0" y="1042.0" curvePoint="false"/>
 <arcpath id="018" x="4405.0" y="986.0" curvePoint="false"/>
 <arcpath id="019" x="4405.0" y="932.0" curvePoint="false"/>
 <arcpath id="020" x="4425.0" y="876.0" curvePoint="false"/>
 <arcpath id="021" x="4425.0" y="822.0" curvePoint="false"/>
 <arcpath id="022" x="4445.0" y="766.0" curvePoint="false"/>
 <arcpath id="023" x="4445.0" y="712.0" curvePoint="false"/>
 <arcpath id="024" x="4465.0" y="656.0" curvePoint="false"/>
 <arcpath id="025" x="4465.0" y="602.0" curvePoint="false"/>
 <arcpath id="026" x="4500.0" y="546.0" curvePoint="false"/>
 <arcpath id="027" x="4503.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInGoal to BallEntersGoal" source="NOT_BallInGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4855.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4855.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="4075.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="4075.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="3725.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="3725.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="4497.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="4503.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallEntersGoal" source="BallInCloseGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4083.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="4095.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="4503.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="4503.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to BallMoving2Goal" source="BallEntersGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4503.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="4515.0" y="492.0" curvePoint="false"/>
 <arcpath id="002" x="4399.0" y="436.0" curvePoint="false"/>
 <arcpath id="003" x="4399.0" y="382.0" curvePoint="false"/>
 <arcpath id="004" x="4295.0" y="326.0" curvePoint="false"/>
 <arcpath id="005" x="4295.0" y="272.0" curvePoint="false"/>
 <arcpath id="006" x="4400.6" y="216.0" curvePoint="false"/>
 <arcpath id="007" x="4403.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_BallStopped" source="BallEntersGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4503.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="4506.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="4495.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="4495.0" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="4505.0" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="4505.0" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="4515.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="4515.0" y="876.0" curvePoint="false"/>
 <arcpath id="008" x="4525.0" y="932.0" curvePoint="false"/>
 <arcpath id="009" x="4525.0" y="986.0" curvePoint="false"/>
 <arcpath id="010" x="4535.0" y="1042.0" curvePoint="false"/>
 <arcpath id="011" x="4535.0" y="1096.0" curvePoint="false"/>
 <arcpath id="012" x="4545.0" y="1152.0" curvePoint="false"/>
 <arcpath id="013" x="4545.0" y="1206.0" curvePoint="false"/>
 <arcpath id="014" x="4545.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="4545.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="4545.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="4545.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="4545.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="4545.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="5138.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="5144.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_GKHasBall" source="BallEntersGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4503.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="4500.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="4465.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="4465.0" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="4445.0" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="4445.0" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="4425.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="4425.0" y="876.0" curvePoint="false"/>
 <arcpath id="008" x="4405.0" y="932.0" curvePoint="false"/>
 <arcpath id="009" x="4405.0" y="986.0" curvePoint="false"/>
 <arcpath id="010" x="4385.0" y="1042.0" curvePoint="false"/>
 <arcpath id="011" x="4385.0" y="1096.0" curvePoint="false"/>
 <arcpath id="012" x="4365.0" y="1152.0" curvePoint="false"/>
 <arcpath id="013" x="4365.0" y="1206.0" curvePoint="false"/>
 <arcpath id="014" x="4365.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="4365.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="4365.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="4365.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="4365.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="4365.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="3643.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="3643.0" y="1646.0" curvePoint="false"/>
 <arcpath id="022" x="3715.0" y="1702.0" curvePoint="false"/>
 <arcpath id="023" x="3715.0" y="1756.0" curvePoint="false"/>
 <arcpath id="024" x="3065.0" y="1812.0" curvePoint="false"/>
 <arcpath id="025" x="3065.0" y="1866.0" curvePoint="false"/>
 <arcpath id="026" x="1456.4" y="1922.0" curvePoint="false"/>
 <arcpath id="027" x="1454.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to BallInGoal" source="BallEntersGoal" target="BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4503.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="4491.0" y="492.0" curvePoint="false"/>
 <arcpath id="002" x="3395.0" y="436.0" curvePoint="false"/>
 <arcpath id="003" x="3395.0" y="382.0" curvePoint="false"/>
 <arcpath id="004" x="3930.0" y="326.0" curvePoint="false"/>
 <arcpath id="005" x="3930.0" y="272.0" curvePoint="false"/>
 <arcpath id="006" x="4737.0" y="216.0" curvePoint="false"/>
 <arcpath id="007" x="4737.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_BallInCloseGoal" source="BallEntersGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4503.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="4509.0" y="492.0" curvePoint="false"/>
 <arcpath id="002" x="4242.0" y="436.0" curvePoint="false"/>
 <arcpath id="003" x="4236.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to BallClearedFromCloseGoal" source="NOT_BallMoving2Goal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4556.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4550.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3813.5714285714284" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3813.5714285714284" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="3662.1428571428573" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="3662.1428571428573" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="3957.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="3963.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallClearedFromCloseGoal" source="NOT_GKHasBall" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1454.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1458.8" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="3105.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="3105.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="3725.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="3725.0" y="1702.0" curvePoint="false"/>
 <arcpath id="006" x="3653.0" y="1646.0" curvePoint="false"/>
 <arcpath id="007" x="3653.0" y="1592.0" curvePoint="false"/>
 <arcpath id="008" x="4445.0" y="1536.0" curvePoint="false"/>
 <arcpath id="009" x="4445.0" y="1482.0" curvePoint="false"/>
 <arcpath id="010" x="4445.0" y="1426.0" curvePoint="false"/>
 <arcpath id="011" x="4445.0" y="1372.0" curvePoint="false"/>
 <arcpath id="012" x="4445.0" y="1316.0" curvePoint="false"/>
 <arcpath id="013" x="4445.0" y="1262.0" curvePoint="false"/>
 <arcpath id="014" x="4445.0" y="1206.0" curvePoint="false"/>
 <arcpath id="015" x="4445.0" y="1152.0" curvePoint="false"/>
 <arcpath id="016" x="4361.666666666667" y="1096.0" curvePoint="false"/>
 <arcpath id="017" x="4361.666666666667" y="1042.0" curvePoint="false"/>
 <arcpath id="018" x="4278.333333333333" y="986.0" curvePoint="false"/>
 <arcpath id="019" x="4278.333333333333" y="932.0" curvePoint="false"/>
 <arcpath id="020" x="4195.0" y="876.0" curvePoint="false"/>
 <arcpath id="021" x="4195.0" y="822.0" curvePoint="false"/>
 <arcpath id="022" x="4111.666666666667" y="766.0" curvePoint="false"/>
 <arcpath id="023" x="4111.666666666667" y="712.0" curvePoint="false"/>
 <arcpath id="024" x="4028.333333333333" y="656.0" curvePoint="false"/>
 <arcpath id="025" x="4028.333333333333" y="602.0" curvePoint="false"/>
 <arcpath id="026" x="3969.0" y="546.0" curvePoint="false"/>
 <arcpath id="027" x="3963.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallClearedFromCloseGoal" source="NOT_BallInPenaltyArea" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3426.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3417.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="3865.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="3865.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="3865.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="3865.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="3865.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="3865.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="3865.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="3865.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="3878.333333333333" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="3878.333333333333" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="3895.0" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="3895.0" y="932.0" curvePoint="false"/>
 <arcpath id="014" x="3905.0" y="876.0" curvePoint="false"/>
 <arcpath id="015" x="3905.0" y="822.0" curvePoint="false"/>
 <arcpath id="016" x="3918.333333333333" y="766.0" curvePoint="false"/>
 <arcpath id="017" x="3918.333333333333" y="712.0" curvePoint="false"/>
 <arcpath id="018" x="3931.666666666667" y="656.0" curvePoint="false"/>
 <arcpath id="019" x="3931.666666666667" y="602.0" curvePoint="false"/>
 <arcpath id="020" x="3963.0" y="546.0" curvePoint="false"/>
 <arcpath id="021" x="3963.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallClearedFromCloseGoal" source="BallInCloseGoal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4083.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="4085.4" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="3963.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="3963.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_BallMoving2Goal" source="BallClearedFromCloseGoal" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3963.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="3957.0" y="492.0" curvePoint="false"/>
 <arcpath id="002" x="3662.1428571428573" y="436.0" curvePoint="false"/>
 <arcpath id="003" x="3662.1428571428573" y="382.0" curvePoint="false"/>
 <arcpath id="004" x="3813.5714285714284" y="326.0" curvePoint="false"/>
 <arcpath id="005" x="3813.5714285714284" y="272.0" curvePoint="false"/>
 <arcpath id="006" x="4550.0" y="216.0" curvePoint="false"/>
 <arcpath id="007" x="4556.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_GKHasBall" source="BallClearedFromCloseGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3963.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="3969.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="4028.333333333333" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="4028.333333333333" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="4111.666666666667" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="4111.666666666667" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="4195.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="4195.0" y="876.0" curvePoint="false"/>
 <arcpath id="008" x="4278.333333333333" y="932.0" curvePoint="false"/>
 <arcpath id="009" x="4278.333333333333" y="986.0" curvePoint="false"/>
 <arcpath id="010" x="4361.666666666667" y="1042.0" curvePoint="false"/>
 <arcpath id="011" x="4361.666666666667" y="1096.0" curvePoint="false"/>
 <arcpath id="012" x="4445.0" y="1152.0" curvePoint="false"/>
 <arcpath id="013" x="4445.0" y="1206.0" curvePoint="false"/>
 <arcpath id="014" x="4445.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="4445.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="4445.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="4445.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="4445.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="4445.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="3653.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="3653.0" y="1646.0" curvePoint="false"/>
 <arcpath id="022" x="3725.0" y="1702.0" curvePoint="false"/>
 <arcpath id="023" x="3725.0" y="1756.0" curvePoint="false"/>
 <arcpath id="024" x="3105.0" y="1812.0" curvePoint="false"/>
 <arcpath id="025" x="3105.0" y="1866.0" curvePoint="false"/>
 <arcpath id="026" x="1458.8" y="1922.0" curvePoint="false"/>
 <arcpath id="027" x="1454.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to BallInPenaltyArea" source="BallClearedFromCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3963.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="3957.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="3905.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="3905.0" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="3865.0" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="3865.0" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="3825.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="3825.0" y="876.0" curvePoint="false"/>
 <arcpath id="008" x="3785.0" y="932.0" curvePoint="false"/>
 <arcpath id="009" x="3785.0" y="986.0" curvePoint="false"/>
 <arcpath id="010" x="3745.0" y="1042.0" curvePoint="false"/>
 <arcpath id="011" x="3745.0" y="1096.0" curvePoint="false"/>
 <arcpath id="012" x="3705.0" y="1152.0" curvePoint="false"/>
 <arcpath id="013" x="3705.0" y="1206.0" curvePoint="false"/>
 <arcpath id="014" x="3705.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="3705.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="3705.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="3705.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="3705.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="3705.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="3253.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="3259.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_BallInCloseGoal" source="BallClearedFromCloseGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3963.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="3969.0" y="492.0" curvePoint="false"/>
 <arcpath id="002" x="4230.0" y="436.0" curvePoint="false"/>
 <arcpath id="003" x="4236.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to BallLeavesPenaltyArea" source="NOT_BallMoving2Goal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4556.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4556.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3846.4285714285716" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3846.4285714285716" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="3735.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="3735.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="4183.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="4189.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallLeavesPenaltyArea" source="NOT_GKHasBall" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1454.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1461.2" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="3185.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="3185.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="3888.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="3888.0" y="1702.0" curvePoint="false"/>
 <arcpath id="006" x="4705.0" y="1646.0" curvePoint="false"/>
 <arcpath id="007" x="4705.0" y="1592.0" curvePoint="false"/>
 <arcpath id="008" x="4705.0" y="1536.0" curvePoint="false"/>
 <arcpath id="009" x="4705.0" y="1482.0" curvePoint="false"/>
 <arcpath id="010" x="4705.0" y="1426.0" curvePoint="false"/>
 <arcpath id="011" x="4705.0" y="1372.0" curvePoint="false"/>
 <arcpath id="012" x="4705.0" y="1316.0" curvePoint="false"/>
 <arcpath id="013" x="4705.0" y="1262.0" curvePoint="false"/>
 <arcpath id="014" x="4705.0" y="1206.0" curvePoint="false"/>
 <arcpath id="015" x="4705.0" y="1152.0" curvePoint="false"/>
 <arcpath id="016" x="4601.666666666667" y="1096.0" curvePoint="false"/>
 <arcpath id="017" x="4601.666666666667" y="1042.0" curvePoint="false"/>
 <arcpath id="018" x="4498.333333333333" y="986.0" curvePoint="false"/>
 <arcpath id="019" x="4498.333333333333" y="932.0" curvePoint="false"/>
 <arcpath id="020" x="4395.0" y="876.0" curvePoint="false"/>
 <arcpath id="021" x="4395.0" y="822.0" curvePoint="false"/>
 <arcpath id="022" x="4291.666666666667" y="766.0" curvePoint="false"/>
 <arcpath id="023" x="4291.666666666667" y="712.0" curvePoint="false"/>
 <arcpath id="024" x="4188.333333333333" y="656.0" curvePoint="false"/>
 <arcpath id="025" x="4188.333333333333" y="602.0" curvePoint="false"/>
 <arcpath id="026" x="4195.0" y="546.0" curvePoint="false"/>
 <arcpath id="027" x="4189.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to BallLeavesPenaltyArea" source="NOT_BallInOffGoal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4576.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="4582.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="4195.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="4189.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallLeavesPenaltyArea" source="BallInPenaltyArea" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3259.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3259.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="3785.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="3785.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="3785.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="3785.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="3785.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="3785.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="3785.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="3785.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="3835.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="3835.0" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="3885.0" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="3885.0" y="932.0" curvePoint="false"/>
 <arcpath id="014" x="3935.0" y="876.0" curvePoint="false"/>
 <arcpath id="015" x="3935.0" y="822.0" curvePoint="false"/>
 <arcpath id="016" x="3985.0" y="766.0" curvePoint="false"/>
 <arcpath id="017" x="3985.0" y="712.0" curvePoint="false"/>
 <arcpath id="018" x="4038.333333333333" y="656.0" curvePoint="false"/>
 <arcpath id="019" x="4038.333333333333" y="602.0" curvePoint="false"/>
 <arcpath id="020" x="4183.0" y="546.0" curvePoint="false"/>
 <arcpath id="021" x="4189.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_BallMoving2Goal" source="BallLeavesPenaltyArea" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4189.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="4183.0" y="492.0" curvePoint="false"/>
 <arcpath id="002" x="3735.0" y="436.0" curvePoint="false"/>
 <arcpath id="003" x="3735.0" y="382.0" curvePoint="false"/>
 <arcpath id="004" x="3846.4285714285716" y="326.0" curvePoint="false"/>
 <arcpath id="005" x="3846.4285714285716" y="272.0" curvePoint="false"/>
 <arcpath id="006" x="4556.0" y="216.0" curvePoint="false"/>
 <arcpath id="007" x="4556.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_GKHasBall" source="BallLeavesPenaltyArea" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4189.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="4195.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="4188.333333333333" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="4188.333333333333" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="4291.666666666667" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="4291.666666666667" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="4395.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="4395.0" y="876.0" curvePoint="false"/>
 <arcpath id="008" x="4498.333333333333" y="932.0" curvePoint="false"/>
 <arcpath id="009" x="4498.333333333333" y="986.0" curvePoint="false"/>
 <arcpath id="010" x="4601.666666666667" y="1042.0" curvePoint="false"/>
 <arcpath id="011" x="4601.666666666667" y="1096.0" curvePoint="false"/>
 <arcpath id="012" x="4705.0" y="1152.0" curvePoint="false"/>
 <arcpath id="013" x="4705.0" y="1206.0" curvePoint="false"/>
 <arcpath id="014" x="4705.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="4705.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="4705.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="4705.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="4705.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="4705.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="4705.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="4705.0" y="1646.0" curvePoint="false"/>
 <arcpath id="022" x="3888.0" y="1702.0" curvePoint="false"/>
 <arcpath id="023" x="3888.0" y="1756.0" curvePoint="false"/>
 <arcpath id="024" x="3185.0" y="1812.0" curvePoint="false"/>
 <arcpath id="025" x="3185.0" y="1866.0" curvePoint="false"/>
 <arcpath id="026" x="1461.2" y="1922.0" curvePoint="false"/>
 <arcpath id="027" x="1454.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to BallInOffGoal" source="BallLeavesPenaltyArea" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4189.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="4189.0" y="492.0" curvePoint="false"/>
 <arcpath id="002" x="4434.0" y="436.0" curvePoint="false"/>
 <arcpath id="003" x="4437.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_BallInPenaltyArea" source="BallLeavesPenaltyArea" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4189.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="4189.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="4068.333333333333" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="4068.333333333333" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="4051.666666666667" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="4051.666666666667" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="4035.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="4035.0" y="876.0" curvePoint="false"/>
 <arcpath id="008" x="4018.333333333333" y="932.0" curvePoint="false"/>
 <arcpath id="009" x="4018.333333333333" y="986.0" curvePoint="false"/>
 <arcpath id="010" x="4001.666666666667" y="1042.0" curvePoint="false"/>
 <arcpath id="011" x="4001.666666666667" y="1096.0" curvePoint="false"/>
 <arcpath id="012" x="3985.0" y="1152.0" curvePoint="false"/>
 <arcpath id="013" x="3985.0" y="1206.0" curvePoint="false"/>
 <arcpath id="014" x="3985.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="3985.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="3985.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="3985.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="3985.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="3985.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="3423.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="3426.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallStopped to BlockedBallLosesSpeed" source="BallStopped" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5019.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="5013.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="4805.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="4805.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="4805.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="4805.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="4805.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="4805.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="4805.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="4805.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="4805.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="4805.0" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="4808.333333333333" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="4808.333333333333" y="932.0" curvePoint="false"/>
 <arcpath id="014" x="4805.0" y="876.0" curvePoint="false"/>
 <arcpath id="015" x="4805.0" y="822.0" curvePoint="false"/>
 <arcpath id="016" x="4805.0" y="766.0" curvePoint="false"/>
 <arcpath id="017" x="4805.0" y="712.0" curvePoint="false"/>
 <arcpath id="018" x="4805.0" y="656.0" curvePoint="false"/>
 <arcpath id="019" x="4805.0" y="602.0" curvePoint="false"/>
 <arcpath id="020" x="4805.0" y="546.0" curvePoint="false"/>
 <arcpath id="021" x="4805.0" y="492.0" curvePoint="false"/>
 <arcpath id="022" x="4805.0" y="436.0" curvePoint="false"/>
 <arcpath id="023" x="4805.0" y="382.0" curvePoint="false"/>
 <arcpath id="024" x="4823.0" y="326.0" curvePoint="false"/>
 <arcpath id="025" x="4823.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BlockedBallLosesSpeed" source="BallMoving2Goal" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4403.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4410.2" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="4820.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="4823.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BlockedBallLosesSpeed to BallStopped" source="BlockedBallLosesSpeed" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4823.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="4823.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="4805.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="4805.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="4805.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="4805.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="4805.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="4805.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="4805.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="4805.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="4805.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="4805.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="4808.333333333333" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="4808.333333333333" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="4805.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="4805.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="4805.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="4805.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="4805.0" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="4805.0" y="1316.0" curvePoint="false"/>
 <arcpath id="020" x="4805.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="4805.0" y="1426.0" curvePoint="false"/>
 <arcpath id="022" x="4805.0" y="1482.0" curvePoint="false"/>
 <arcpath id="023" x="4805.0" y="1536.0" curvePoint="false"/>
 <arcpath id="024" x="5013.0" y="1592.0" curvePoint="false"/>
 <arcpath id="025" x="5019.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BlockedBallLosesSpeed to NOT_BallMoving2Goal" source="BlockedBallLosesSpeed" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4823.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="4826.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="4568.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="4556.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to OpponentRecoversBall" source="NOT_GKHasBall" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1454.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1446.8" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="2445.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="2445.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="4599.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="4599.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallStopped to OpponentRecoversBall" source="BallStopped" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5019.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="5019.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4596.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4599.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="OpponentRecoversBall to NOT_GKHasBall" source="OpponentRecoversBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4599.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4599.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="2445.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="2445.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="1446.8" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="1454.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="OpponentRecoversBall to NOT_BallStopped" source="OpponentRecoversBall" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4599.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4602.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="5153.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="5144.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to CaughtBallStops" source="GKHasBall" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1343.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1331.0" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="1045.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="1045.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="1354.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="1354.0" y="1702.0" curvePoint="false"/>
 <arcpath id="006" x="565.0" y="1646.0" curvePoint="false"/>
 <arcpath id="007" x="565.0" y="1592.0" curvePoint="false"/>
 <arcpath id="008" x="565.0" y="1536.0" curvePoint="false"/>
 <arcpath id="009" x="565.0" y="1482.0" curvePoint="false"/>
 <arcpath id="010" x="565.0" y="1426.0" curvePoint="false"/>
 <arcpath id="011" x="565.0" y="1372.0" curvePoint="false"/>
 <arcpath id="012" x="105.0" y="1316.0" curvePoint="false"/>
 <arcpath id="013" x="105.0" y="1262.0" curvePoint="false"/>
 <arcpath id="014" x="105.0" y="1206.0" curvePoint="false"/>
 <arcpath id="015" x="105.0" y="1152.0" curvePoint="false"/>
 <arcpath id="016" x="105.0" y="1096.0" curvePoint="false"/>
 <arcpath id="017" x="105.0" y="1042.0" curvePoint="false"/>
 <arcpath id="018" x="105.0" y="986.0" curvePoint="false"/>
 <arcpath id="019" x="105.0" y="932.0" curvePoint="false"/>
 <arcpath id="020" x="105.0" y="876.0" curvePoint="false"/>
 <arcpath id="021" x="105.0" y="822.0" curvePoint="false"/>
 <arcpath id="022" x="105.0" y="766.0" curvePoint="false"/>
 <arcpath id="023" x="105.0" y="712.0" curvePoint="false"/>
 <arcpath id="024" x="105.0" y="656.0" curvePoint="false"/>
 <arcpath id="025" x="105.0" y="602.0" curvePoint="false"/>
 <arcpath id="026" x="105.0" y="546.0" curvePoint="false"/>
 <arcpath id="027" x="105.0" y="492.0" curvePoint="false"/>
 <arcpath id="028" x="105.0" y="436.0" curvePoint="false"/>
 <arcpath id="029" x="105.0" y="382.0" curvePoint="false"/>
 <arcpath id="030" x="123.0" y="326.0" curvePoint="false"/>
 <arcpath id="031" x="123.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to CaughtBallStops" source="BallMoving2Goal" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4403.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4391.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="120.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="123.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="CaughtBallStops to GKHasBall" source="CaughtBallStops" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="123.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="123.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="105.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="105.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="105.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="105.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="105.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="105.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="105.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="105.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="105.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="105.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="105.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="105.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="105.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="105.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="105.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="105.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="105.0" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="105.0" y="1316.0" curvePoint="false"/>
 <arcpath id="020" x="565.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="565.0" y="1426.0" curvePoint="false"/>
 <arcpath id="022" x="565.0" y="1482.0" curvePoint="false"/>
 <arcpath id="023" x="565.0" y="1536.0" curvePoint="false"/>
 <arcpath id="024" x="565.0" y="1592.0" curvePoint="false"/>
 <arcpath id="025" x="565.0" y="1646.0" curvePoint="false"/>
 <arcpath id="026" x="1354.0" y="1702.0" curvePoint="false"/>
 <arcpath id="027" x="1354.0" y="1756.0" curvePoint="false"/>
 <arcpath id="028" x="1045.0" y="1812.0" curvePoint="false"/>
 <arcpath id="029" x="1045.0" y="1866.0" curvePoint="false"/>
 <arcpath id="030" x="1331.0" y="1922.0" curvePoint="false"/>
 <arcpath id="031" x="1343.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="CaughtBallStops to NOT_BallMoving2Goal" source="CaughtBallStops" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="123.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="126.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="4544.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="4556.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2937.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2938.714285714286" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4087.6" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4090.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3259.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3266.2" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4092.4" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4090.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2756.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2759.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4082.8" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4090.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKInGoal to GKFollowsBallToPenaltyArea.from_GKInGoal" source="GKInGoal" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4783.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4780.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4097.2" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4090.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4090.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4087.6" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2938.714285714286" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2937.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4090.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4092.4" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3266.2" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3259.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4090.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4078.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2606.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2603.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to NOT_GKInGoal" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4090.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4102.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="4887.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="4887.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2937.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2949.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="5098.6" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="5101.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3259.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3271.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="5103.4" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="5101.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2756.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2765.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="5093.8" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="5101.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKInCloseGoal to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="GKInCloseGoal" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3681.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3690.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="5108.2" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="5101.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5101.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="5098.6" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2949.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2937.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5101.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="5103.4" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3271.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3259.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5101.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="5089.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2612.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2603.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to NOT_GKInCloseGoal" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="NOT_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5101.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="5113.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3829.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3820.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2937.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2925.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1030.2" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1023.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3259.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3247.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1035.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1023.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2756.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2747.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1025.4" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1023.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKInOffGoal to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="GKInOffGoal" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1583.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1580.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1011.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1023.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1023.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1030.2" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2925.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2937.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1023.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1035.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3247.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3259.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1023.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1020.6" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2594.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2603.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to NOT_GKInOffGoal" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1023.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1015.8" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="1705.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="1708.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInGoal" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2937.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2945.5714285714284" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4775.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4787.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4083.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="4090.2" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="4376.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="4376.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="4358.333333333333" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="4358.333333333333" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="4515.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="4515.0" y="766.0" curvePoint="false"/>
 <arcpath id="008" x="4651.666666666667" y="822.0" curvePoint="false"/>
 <arcpath id="009" x="4651.666666666667" y="876.0" curvePoint="false"/>
 <arcpath id="010" x="4798.333333333333" y="932.0" curvePoint="false"/>
 <arcpath id="011" x="4798.333333333333" y="986.0" curvePoint="false"/>
 <arcpath id="012" x="4945.0" y="1042.0" curvePoint="false"/>
 <arcpath id="013" x="4945.0" y="1096.0" curvePoint="false"/>
 <arcpath id="014" x="4945.0" y="1152.0" curvePoint="false"/>
 <arcpath id="015" x="4945.0" y="1206.0" curvePoint="false"/>
 <arcpath id="016" x="4945.0" y="1262.0" curvePoint="false"/>
 <arcpath id="017" x="4945.0" y="1316.0" curvePoint="false"/>
 <arcpath id="018" x="4945.0" y="1372.0" curvePoint="false"/>
 <arcpath id="019" x="4945.0" y="1426.0" curvePoint="false"/>
 <arcpath id="020" x="4945.0" y="1482.0" curvePoint="false"/>
 <arcpath id="021" x="4945.0" y="1536.0" curvePoint="false"/>
 <arcpath id="022" x="5279.0" y="1592.0" curvePoint="false"/>
 <arcpath id="023" x="5279.0" y="1646.0" curvePoint="false"/>
 <arcpath id="024" x="4799.0" y="1702.0" curvePoint="false"/>
 <arcpath id="025" x="4787.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3820.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3823.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4784.6" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4787.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKInGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="GKInGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4783.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4786.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4789.4" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4787.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4787.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4775.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2945.5714285714284" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2937.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4787.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4799.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="5279.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="5279.0" y="1592.0" curvePoint="false"/>
 <arcpath id="004" x="4945.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="4945.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="4945.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="4945.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="4945.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="4945.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="4945.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="4945.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="4945.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="4945.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="4798.333333333333" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="4798.333333333333" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="4651.666666666667" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="4651.666666666667" y="822.0" curvePoint="false"/>
 <arcpath id="018" x="4515.0" y="766.0" curvePoint="false"/>
 <arcpath id="019" x="4515.0" y="712.0" curvePoint="false"/>
 <arcpath id="020" x="4358.333333333333" y="656.0" curvePoint="false"/>
 <arcpath id="021" x="4358.333333333333" y="602.0" curvePoint="false"/>
 <arcpath id="022" x="4376.0" y="546.0" curvePoint="false"/>
 <arcpath id="023" x="4376.0" y="492.0" curvePoint="false"/>
 <arcpath id="024" x="4090.2" y="436.0" curvePoint="false"/>
 <arcpath id="025" x="4083.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4787.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4779.8" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3684.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3681.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to NOT_GKInGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4787.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4794.2" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="4893.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="4887.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2937.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2935.285714285714" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2885.4" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2883.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4083.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="4075.8" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="3635.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="3635.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="3205.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="3205.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="2775.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="2775.0" y="766.0" curvePoint="false"/>
 <arcpath id="008" x="2345.0" y="822.0" curvePoint="false"/>
 <arcpath id="009" x="2345.0" y="876.0" curvePoint="false"/>
 <arcpath id="010" x="1915.0" y="932.0" curvePoint="false"/>
 <arcpath id="011" x="1915.0" y="986.0" curvePoint="false"/>
 <arcpath id="012" x="1485.0" y="1042.0" curvePoint="false"/>
 <arcpath id="013" x="1485.0" y="1096.0" curvePoint="false"/>
 <arcpath id="014" x="2005.0" y="1152.0" curvePoint="false"/>
 <arcpath id="015" x="2005.0" y="1206.0" curvePoint="false"/>
 <arcpath id="016" x="2005.0" y="1262.0" curvePoint="false"/>
 <arcpath id="017" x="2005.0" y="1316.0" curvePoint="false"/>
 <arcpath id="018" x="2165.0" y="1372.0" curvePoint="false"/>
 <arcpath id="019" x="2165.0" y="1426.0" curvePoint="false"/>
 <arcpath id="020" x="2165.0" y="1482.0" curvePoint="false"/>
 <arcpath id="021" x="2165.0" y="1536.0" curvePoint="false"/>
 <arcpath id="022" x="2435.0" y="1592.0" curvePoint="false"/>
 <arcpath id="023" x="2435.0" y="1646.0" curvePoint="false"/>
 <arcpath id="024" x="2871.0" y="1702.0" curvePoint="false"/>
 <arcpath id="025" x="2883.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3820.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3817.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2895.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2883.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKInPenaltyArea to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="GKInPenaltyArea" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2603.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2600.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2875.8" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2883.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2883.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2885.4" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2935.285714285714" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2937.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2883.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2871.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2435.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2435.0" y="1592.0" curvePoint="false"/>
 <arcpath id="004" x="2165.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="2165.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="2165.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="2165.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="2005.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="2005.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="2005.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="2005.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="1485.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="1485.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="1915.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="1915.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="2345.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="2345.0" y="822.0" curvePoint="false"/>
 <arcpath id="018" x="2775.0" y="766.0" curvePoint="false"/>
 <arcpath id="019" x="2775.0" y="712.0" curvePoint="false"/>
 <arcpath id="020" x="3205.0" y="656.0" curvePoint="false"/>
 <arcpath id="021" x="3205.0" y="602.0" curvePoint="false"/>
 <arcpath id="022" x="3635.0" y="546.0" curvePoint="false"/>
 <arcpath id="023" x="3635.0" y="492.0" curvePoint="false"/>
 <arcpath id="024" x="4075.8" y="436.0" curvePoint="false"/>
 <arcpath id="025" x="4083.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2883.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2890.2" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3678.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3681.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to NOT_GKInPenaltyArea" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="NOT_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2883.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2880.6" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2753.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2756.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2937.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2928.4285714285716" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1905.4" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1903.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4083.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="4071.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="3615.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="3615.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="3165.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="3165.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="2715.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="2715.0" y="766.0" curvePoint="false"/>
 <arcpath id="008" x="2265.0" y="822.0" curvePoint="false"/>
 <arcpath id="009" x="2265.0" y="876.0" curvePoint="false"/>
 <arcpath id="010" x="1815.0" y="932.0" curvePoint="false"/>
 <arcpath id="011" x="1815.0" y="986.0" curvePoint="false"/>
 <arcpath id="012" x="1365.0" y="1042.0" curvePoint="false"/>
 <arcpath id="013" x="1365.0" y="1096.0" curvePoint="false"/>
 <arcpath id="014" x="1725.0" y="1152.0" curvePoint="false"/>
 <arcpath id="015" x="1725.0" y="1206.0" curvePoint="false"/>
 <arcpath id="016" x="1725.0" y="1262.0" curvePoint="false"/>
 <arcpath id="017" x="1725.0" y="1316.0" curvePoint="false"/>
 <arcpath id="018" x="1405.0" y="1372.0" curvePoint="false"/>
 <arcpath id="019" x="1405.0" y="1426.0" curvePoint="false"/>
 <arcpath id="020" x="1405.0" y="1482.0" curvePoint="false"/>
 <arcpath id="021" x="1405.0" y="1536.0" curvePoint="false"/>
 <arcpath id="022" x="1885.0" y="1592.0" curvePoint="false"/>
 <arcpath id="023" x="1885.0" y="1646.0" curvePoint="false"/>
 <arcpath id="024" x="1900.6" y="1702.0" curvePoint="false"/>
 <arcpath id="025" x="1903.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3820.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3811.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1915.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1903.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKInOffGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="GKInOffGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1583.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1586.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1891.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1903.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1903.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1905.4" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2928.4285714285716" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2937.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1903.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1900.6" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="1885.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="1885.0" y="1592.0" curvePoint="false"/>
 <arcpath id="004" x="1405.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="1405.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="1405.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="1405.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="1725.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="1725.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="1725.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="1725.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="1365.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="1365.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="1815.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="1815.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="2265.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="2265.0" y="822.0" curvePoint="false"/>
 <arcpath id="018" x="2715.0" y="766.0" curvePoint="false"/>
 <arcpath id="019" x="2715.0" y="712.0" curvePoint="false"/>
 <arcpath id="020" x="3165.0" y="656.0" curvePoint="false"/>
 <arcpath id="021" x="3165.0" y="602.0" curvePoint="false"/>
 <arcpath id="022" x="3615.0" y="546.0" curvePoint="false"/>
 <arcpath id="023" x="3615.0" y="492.0" curvePoint="false"/>
 <arcpath id="024" x="4071.0" y="436.0" curvePoint="false"/>
 <arcpath id="025" x="4083.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1903.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1910.2" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3672.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3681.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to NOT_GKInOffGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1903.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1895.8" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="1711.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="1708.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to GKLeavesPosition" source="NOT_GKInGoal" target="GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4887.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4881.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1409.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1403.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to GKLeavesPosition" source="GKInPosition" target="GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1203.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1203.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1397.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1403.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKLeavesPosition to NOT_GKInGoal" source="GKLeavesPosition" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1403.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1409.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="4881.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="4887.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKLeavesPosition to NOT_GKInPosition" source="GKLeavesPosition" target="NOT_GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1403.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1403.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="1335.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="1335.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallMovesAwayFromGK" source="NOT_GKHasBall" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1454.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1442.0" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="2255.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="2255.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="4418.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="4418.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallMovesAwayFromGK" source="NOT_BallStopped" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5144.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="5147.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4424.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4418.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to BallMovesAwayFromGK" source="GKClose2Ball" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2937.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2942.1428571428573" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4412.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4418.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_GKHasBall" source="BallMovesAwayFromGK" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4418.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4418.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="2255.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="2255.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="1442.0" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="1454.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_BallStopped" source="BallMovesAwayFromGK" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4418.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4424.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="5147.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="5144.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_GKClose2Ball" source="BallMovesAwayFromGK" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4418.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4418.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3078.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3069.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to GKStartsMoving" source="BallMoving2Goal" target="GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4403.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4415.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="5012.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="5018.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKStopped to GKStartsMoving" source="GKStopped" target="GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5001.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="5001.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="5018.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="5018.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKStartsMoving to BallMoving2Goal" source="GKStartsMoving" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5018.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="5012.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="4415.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="4403.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKStartsMoving to NOT_GKStopped" source="GKStartsMoving" target="NOT_GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5018.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="5024.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="5112.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="5112.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GameStart to GameEnds" source="GameStart" target="GameEnds"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5251.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="5251.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="5158.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="5164.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GameOver to GameEnds" source="NOT_GameOver" target="GameEnds"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5605.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="5605.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="5170.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="5164.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GameEnds to GameStart" source="GameEnds" target="GameStart"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5164.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="5158.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="5251.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="5251.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GameEnds to GameOver" source="GameEnds" target="GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5164.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="5164.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="5501.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="5501.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to GKLosesSightOfBall" source="NOT_GKHasBall" target="GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1454.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1444.4" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="2416.4285714285716" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="2416.4285714285716" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="3916.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="3916.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to GKLosesSightOfBall" source="GKSeeBall" target="GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2203.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2212.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3913.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3916.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKLosesSightOfBall to NOT_GKHasBall" source="GKLosesSightOfBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3916.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3916.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="2416.4285714285716" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="2416.4285714285716" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="1444.4" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="1454.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKLosesSightOfBall to NOT_GKSeeBall" source="GKLosesSightOfBall" target="NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3916.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3919.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2317.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2314.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKSeeBall to GKSeesBallAgain" source="NOT_GKSeeBall" target="GKSeesBallAgain"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2314.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2311.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3756.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3753.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKSeesBallAgain to GKSeeBall" source="GKSeesBallAgain" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3753.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3750.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2206.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2203.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to CloseTheShotAngle.GKClose2Ball" source="action.CloseTheShotAngle" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12529.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="12523.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="7829.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="7829.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CloseTheShotAngle.GKClose2Ball" source="GKSeeBall" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2203.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2199.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="7823.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="7829.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to CloseTheShotAngle.GKClose2Ball" source="NOT_GKClose2Ball" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3069.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3069.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="3069.0" y="1544.0" curvePoint="false"/>
 <arcpath id="003" x="7835.0" y="1544.0" curvePoint="false"/>
 <arcpath id="004" x="7835.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="7829.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to action.CloseTheShotAngle" source="CloseTheShotAngle.GKClose2Ball" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7829.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="7829.0" y="1482.0" curvePoint="false"/>
 <arcpath id="002" x="12523.0" y="1426.0" curvePoint="false"/>
 <arcpath id="003" x="12529.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to GKSeeBall" source="CloseTheShotAngle.GKClose2Ball" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7829.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="7823.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="2199.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="2203.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to GKClose2Ball" source="CloseTheShotAngle.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7829.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="7829.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="2925.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="2937.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to CloseTheShotAngle.BallStopped" source="action.CloseTheShotAngle" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12529.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="12529.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="9437.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="9437.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CloseTheShotAngle.BallStopped" source="GKSeeBall" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2203.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2215.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="9431.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="9437.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to CloseTheShotAngle.BallStopped" source="NOT_BallStopped" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5144.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="5150.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="9443.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="9437.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to action.CloseTheShotAngle" source="CloseTheShotAngle.BallStopped" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9437.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="9437.0" y="1482.0" curvePoint="false"/>
 <arcpath id="002" x="12529.0" y="1426.0" curvePoint="false"/>
 <arcpath id="003" x="12529.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to GKSeeBall" source="CloseTheShotAngle.BallStopped" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9437.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="9431.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="2215.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="2203.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to BallStopped" source="CloseTheShotAngle.BallStopped" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9437.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="9437.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="5025.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="5019.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.KickBall to KickBall.NOT_GKHasBall" source="action.KickBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11715.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="11712.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="7041.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="7038.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to KickBall.NOT_GKHasBall" source="GKSeeBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2203.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2200.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2200.0" y="1654.0" curvePoint="false"/>
 <arcpath id="003" x="1555.0" y="1654.0" curvePoint="false"/>
 <arcpath id="004" x="1555.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="1555.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="7035.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="7038.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to KickBall.NOT_GKHasBall" source="GKHasBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1343.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1343.0" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="7035.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="7038.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to action.KickBall" source="KickBall.NOT_GKHasBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7038.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="7041.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="11712.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="11715.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to GKSeeBall" source="KickBall.NOT_GKHasBall" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7038.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="7035.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="1555.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="1555.0" y="1702.0" curvePoint="false"/>
 <arcpath id="004" x="1555.0" y="1654.0" curvePoint="false"/>
 <arcpath id="005" x="2200.0" y="1654.0" curvePoint="false"/>
 <arcpath id="006" x="2200.0" y="1646.0" curvePoint="false"/>
 <arcpath id="007" x="2203.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to NOT_GKHasBall" source="KickBall.NOT_GKHasBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7038.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="7041.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="1466.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="1454.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to CatchBall.GKHasBall" source="action.CatchBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11308.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="11296.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="6863.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="6857.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CatchBall.GKHasBall" source="GKSeeBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2203.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2194.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2194.0" y="1650.0" curvePoint="false"/>
 <arcpath id="003" x="1545.0" y="1650.0" curvePoint="false"/>
 <arcpath id="004" x="1545.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="1545.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="6851.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="6857.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to CatchBall.GKHasBall" source="GKClose2Ball" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2937.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2931.8571428571427" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2220.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2220.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="6857.0" y="1812.0" curvePoint="false"/>
 <arcpath id="005" x="6857.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to CatchBall.GKHasBall" source="NOT_GKHasBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1454.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1463.6" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="6860.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="6857.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to action.CatchBall" source="CatchBall.GKHasBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6857.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="6863.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="11296.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="11308.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKSeeBall" source="CatchBall.GKHasBall" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6857.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="6851.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="1545.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="1545.0" y="1702.0" curvePoint="false"/>
 <arcpath id="004" x="1545.0" y="1650.0" curvePoint="false"/>
 <arcpath id="005" x="2194.0" y="1650.0" curvePoint="false"/>
 <arcpath id="006" x="2194.0" y="1646.0" curvePoint="false"/>
 <arcpath id="007" x="2203.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKClose2Ball" source="CatchBall.GKHasBall" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6857.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="6857.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="2220.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="2220.0" y="1702.0" curvePoint="false"/>
 <arcpath id="004" x="2931.8571428571427" y="1646.0" curvePoint="false"/>
 <arcpath id="005" x="2937.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKHasBall" source="CatchBall.GKHasBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6857.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="6854.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="1337.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="1343.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="action.DefendOnGoalLine" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12320.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="12320.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="9077.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="9077.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="GKSeeBall" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2203.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2211.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="9069.8" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="9077.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="GKInPosition" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1203.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1207.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="9065.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="9077.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="NOT_GKInGoal" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4887.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4893.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="9089.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="9077.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKInCloseGoal to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="GKInCloseGoal" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3681.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3681.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="9074.6" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="9077.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to action.DefendOnGoalLine" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9077.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="9077.0" y="1482.0" curvePoint="false"/>
 <arcpath id="002" x="12320.0" y="1426.0" curvePoint="false"/>
 <arcpath id="003" x="12320.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to GKSeeBall" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9077.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="9069.8" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="2211.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="2203.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to GKInPosition" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9077.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="9065.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1207.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1203.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to GKInGoal" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9077.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="9084.2" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="4789.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="4783.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to NOT_GKInCloseGoal" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="NOT_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9077.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="9079.4" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="3820.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="3820.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="action.DefendOnGoalLine" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12320.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="12312.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="8087.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="8087.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="GKSeeBall" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2203.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2203.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="8079.8" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="8087.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="GKInPosition" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1203.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1199.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="8075.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="8087.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="NOT_GKInGoal" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4887.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4887.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="8099.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="8087.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKInPenaltyArea to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="GKInPenaltyArea" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2603.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2603.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="8084.6" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="8087.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to action.DefendOnGoalLine" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8087.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8087.0" y="1482.0" curvePoint="false"/>
 <arcpath id="002" x="12312.0" y="1426.0" curvePoint="false"/>
 <arcpath id="003" x="12320.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to GKSeeBall" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8087.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8079.8" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="2203.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="2203.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to GKInPosition" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8087.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8075.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1199.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1203.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to GKInGoal" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8087.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8094.2" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="4783.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="4783.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to NOT_GKInPenaltyArea" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="NOT_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8087.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8089.4" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="2756.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="2756.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="action.DefendOnGoalLine" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12320.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="12308.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="7477.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="7477.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="GKSeeBall" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2203.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2195.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="7479.4" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="7477.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="GKInPosition" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1203.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1195.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="7465.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="7477.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="NOT_GKInGoal" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4887.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4881.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="7489.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="7477.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKInOffGoal to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="GKInOffGoal" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1583.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1583.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="7469.8" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="7477.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to action.DefendOnGoalLine" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7477.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="7477.0" y="1482.0" curvePoint="false"/>
 <arcpath id="002" x="12308.0" y="1426.0" curvePoint="false"/>
 <arcpath id="003" x="12320.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to GKSeeBall" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7477.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="7479.4" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="2195.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="2203.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to GKInPosition" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7477.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="7465.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1195.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1203.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to GKInGoal" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7477.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="7484.2" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="4777.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="4783.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to NOT_GKInOffGoal" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7477.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="7474.6" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1708.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1708.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.BallStopped" source="action.DefendOnGoalLine" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12320.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="12316.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="8467.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="8467.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.BallStopped" source="GKSeeBall" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2203.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2207.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="8464.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="8467.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.BallStopped" source="GKInPosition" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1203.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1203.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="8458.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="8467.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to DefendOnGoalLine.BallStopped" source="NOT_BallStopped" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5144.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="5144.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="8476.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="8467.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to action.DefendOnGoalLine" source="DefendOnGoalLine.BallStopped" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8467.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8467.0" y="1482.0" curvePoint="false"/>
 <arcpath id="002" x="12316.0" y="1426.0" curvePoint="false"/>
 <arcpath id="003" x="12320.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to GKSeeBall" source="DefendOnGoalLine.BallStopped" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8467.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8464.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="2207.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="2203.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to GKInPosition" source="DefendOnGoalLine.BallStopped" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8467.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8458.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1203.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1203.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to BallStopped" source="DefendOnGoalLine.BallStopped" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8467.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8470.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="5019.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="5019.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to Go2HomePosition.GKInPosition" source="action.Go2HomePosition" target="Go2HomePosition.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10608.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="10602.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="5817.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="5817.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPosition to Go2HomePosition.GKInPosition" source="NOT_GKInPosition" target="Go2HomePosition.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1335.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1335.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="7329.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="7329.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="8159.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="8159.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="8159.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="8159.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="8159.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="8159.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="5820.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="5817.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="Go2HomePosition.GKInPosition to action.Go2HomePosition" source="Go2HomePosition.GKInPosition" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5817.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="5817.0" y="1042.0" curvePoint="false"/>
 <arcpath id="002" x="10602.0" y="986.0" curvePoint="false"/>
 <arcpath id="003" x="10608.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="Go2HomePosition.GKInPosition to GKInPosition" source="Go2HomePosition.GKInPosition" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5817.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="5814.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="5909.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="5909.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="6019.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="6019.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="6219.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="6219.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="6219.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="6219.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="1191.0" y="1592.0" curvePoint="false"/>
 <arcpath id="011" x="1203.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.GoTowardsTheBall to GoTowardsTheBall.GKClose2Ball" source="action.GoTowardsTheBall" target="GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12350.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="12347.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="7397.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="7397.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to GoTowardsTheBall.GKClose2Ball" source="GKSeeBall" target="GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2203.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2191.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="7359.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="7359.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="7362.333333333334" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="7362.333333333334" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="7365.666666666666" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="7365.666666666666" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="7369.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="7369.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="7372.333333333334" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="7372.333333333334" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="7375.666666666666" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="7375.666666666666" y="932.0" curvePoint="false"/>
 <arcpath id="014" x="7391.0" y="876.0" curvePoint="false"/>
 <arcpath id="015" x="7397.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to GoTowardsTheBall.GKClose2Ball" source="NOT_GKClose2Ball" target="GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3069.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3063.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="3063.0" y="1540.0" curvePoint="false"/>
 <arcpath id="003" x="7801.0" y="1540.0" curvePoint="false"/>
 <arcpath id="004" x="7801.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="7801.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="7512.333333333334" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="7512.333333333334" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="7485.666666666666" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="7485.666666666666" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="7459.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="7459.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="7432.333333333334" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="7432.333333333334" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="7405.666666666666" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="7405.666666666666" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="7397.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="7397.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GoTowardsTheBall.GKClose2Ball to action.GoTowardsTheBall" source="GoTowardsTheBall.GKClose2Ball" target="action.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7397.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="7397.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="12347.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="12350.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GoTowardsTheBall.GKClose2Ball to GKSeeBall" source="GoTowardsTheBall.GKClose2Ball" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7397.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="7391.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="7375.666666666666" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="7375.666666666666" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="7372.333333333334" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="7372.333333333334" y="1096.0" curvePoint="false"/>
 <arcpath id="006" x="7369.0" y="1152.0" curvePoint="false"/>
 <arcpath id="007" x="7369.0" y="1206.0" curvePoint="false"/>
 <arcpath id="008" x="7365.666666666666" y="1262.0" curvePoint="false"/>
 <arcpath id="009" x="7365.666666666666" y="1316.0" curvePoint="false"/>
 <arcpath id="010" x="7362.333333333334" y="1372.0" curvePoint="false"/>
 <arcpath id="011" x="7362.333333333334" y="1426.0" curvePoint="false"/>
 <arcpath id="012" x="7359.0" y="1482.0" curvePoint="false"/>
 <arcpath id="013" x="7359.0" y="1536.0" curvePoint="false"/>
 <arcpath id="014" x="2191.0" y="1592.0" curvePoint="false"/>
 <arcpath id="015" x="2203.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GoTowardsTheBall.GKClose2Ball to GKClose2Ball" source="GoTowardsTheBall.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7397.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="7403.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="7509.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="7509.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="7639.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="7639.0" y="1096.0" curvePoint="false"/>
 <arcpath id="006" x="7769.0" y="1152.0" curvePoint="false"/>
 <arcpath id="007" x="7769.0" y="1206.0" curvePoint="false"/>
 <arcpath id="008" x="7899.0" y="1262.0" curvePoint="false"/>
 <arcpath id="009" x="7899.0" y="1316.0" curvePoint="false"/>
 <arcpath id="010" x="8029.0" y="1372.0" curvePoint="false"/>
 <arcpath id="011" x="8029.0" y="1426.0" curvePoint="false"/>
 <arcpath id="012" x="8439.0" y="1482.0" curvePoint="false"/>
 <arcpath id="013" x="8439.0" y="1536.0" curvePoint="false"/>
 <arcpath id="014" x="2931.0" y="1592.0" curvePoint="false"/>
 <arcpath id="015" x="2937.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.begin to BallInterception.when.BallInPenaltyArea" source="BallInterception.begin" target="BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12008.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="11999.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="11916.666666666666" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="11916.666666666666" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="11868.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="11868.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallInterception.when.BallInPenaltyArea" source="BallInPenaltyArea" target="BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3259.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3265.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="13510.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="13510.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="13510.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="13510.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="13510.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="13510.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="13510.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="13510.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="13510.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="13510.0" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="13510.0" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="13510.0" y="932.0" curvePoint="false"/>
 <arcpath id="014" x="13233.333333333334" y="876.0" curvePoint="false"/>
 <arcpath id="015" x="13233.333333333334" y="822.0" curvePoint="false"/>
 <arcpath id="016" x="12956.666666666668" y="766.0" curvePoint="false"/>
 <arcpath id="017" x="12956.666666666668" y="712.0" curvePoint="false"/>
 <arcpath id="018" x="12680.0" y="656.0" curvePoint="false"/>
 <arcpath id="019" x="12680.0" y="602.0" curvePoint="false"/>
 <arcpath id="020" x="12403.333333333332" y="546.0" curvePoint="false"/>
 <arcpath id="021" x="12403.333333333332" y="492.0" curvePoint="false"/>
 <arcpath id="022" x="12126.666666666666" y="436.0" curvePoint="false"/>
 <arcpath id="023" x="12126.666666666666" y="382.0" curvePoint="false"/>
 <arcpath id="024" x="11871.0" y="326.0" curvePoint="false"/>
 <arcpath id="025" x="11868.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea to BallInterception.when.BallInPenaltyArea.held" source="BallInterception.when.BallInPenaltyArea" target="BallInterception.when.BallInPenaltyArea.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11868.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="11865.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="11785.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="11785.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="11648.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="11648.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea to BallInPenaltyArea" source="BallInterception.when.BallInPenaltyArea" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11868.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="11871.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="12126.666666666666" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="12126.666666666666" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="12403.333333333332" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="12403.333333333332" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="12680.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="12680.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="12956.666666666668" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="12956.666666666668" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="13233.333333333334" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="13233.333333333334" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="13510.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="13510.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="13510.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="13510.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="13510.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="13510.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="13510.0" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="13510.0" y="1316.0" curvePoint="false"/>
 <arcpath id="020" x="13510.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="13510.0" y="1426.0" curvePoint="false"/>
 <arcpath id="022" x="13510.0" y="1482.0" curvePoint="false"/>
 <arcpath id="023" x="13510.0" y="1536.0" curvePoint="false"/>
 <arcpath id="024" x="3265.0" y="1592.0" curvePoint="false"/>
 <arcpath id="025" x="3259.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.T0" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.T0"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11648.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="11654.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="11708.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="11708.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T0 to BallInterception.LeaveOrStay.T0.taken" source="BallInterception.LeaveOrStay.T0" target="BallInterception.LeaveOrStay.T0.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11708.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="11708.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="11708.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="11708.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T0.taken to BallInterception.call.LeaveGoal" source="BallInterception.LeaveOrStay.T0.taken" target="BallInterception.call.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11708.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="11708.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="11708.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="11708.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.call.LeaveGoal to task.LeaveGoal" source="BallInterception.call.LeaveGoal" target="task.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11708.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="11705.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="10088.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="10088.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.call.LeaveGoal to LeaveGoal.begin" source="BallInterception.call.LeaveGoal" target="LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11708.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="11711.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="12088.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="12088.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.begin to LeaveGoal.when.NOT_GKClose2Ball" source="LeaveGoal.begin" target="LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12088.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="12088.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="11968.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="11968.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.when.NOT_GKClose2Ball" source="NOT_GKClose2Ball" target="LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3069.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3075.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="11483.333333333334" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="11483.333333333334" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="11600.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="11600.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="12021.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="12021.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="12264.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="12264.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="11971.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="11968.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball to LeaveGoal.when.NOT_GKClose2Ball.held" source="LeaveGoal.when.NOT_GKClose2Ball" target="LeaveGoal.when.NOT_GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11968.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="11965.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="11982.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="11982.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball to NOT_GKClose2Ball" source="LeaveGoal.when.NOT_GKClose2Ball" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11968.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="11971.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="12264.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="12264.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="12021.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="12021.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="11600.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="11600.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="11483.333333333334" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="11483.333333333334" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="3075.0" y="1592.0" curvePoint="false"/>
 <arcpath id="011" x="3069.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball.held to LeaveGoal.start.CloseTheShotAngle" source="LeaveGoal.when.NOT_GKClose2Ball.held" target="LeaveGoal.start.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11982.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="11982.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="12049.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="12049.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CloseTheShotAngle to action.CloseTheShotAngle" source="LeaveGoal.start.CloseTheShotAngle" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12049.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="12052.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="12529.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="12529.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CloseTheShotAngle to LeaveGoal.CloseTheShotAngle.running" source="LeaveGoal.start.CloseTheShotAngle" target="LeaveGoal.CloseTheShotAngle.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12049.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="12046.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="11668.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="11668.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to LeaveGoal.stop.CloseTheShotAngle" source="action.CloseTheShotAngle" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12529.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="12535.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="11671.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="11668.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CloseTheShotAngle.running to LeaveGoal.stop.CloseTheShotAngle" source="LeaveGoal.CloseTheShotAngle.running" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11668.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="11668.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="11665.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="11668.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to LeaveGoal.stop.CloseTheShotAngle" source="GKClose2Ball" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2937.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2937.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="11665.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="11668.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CloseTheShotAngle to LeaveGoal.loop" source="LeaveGoal.stop.CloseTheShotAngle" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11668.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="11671.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="11610.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="11610.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="11687.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="11687.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="11510.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="11510.0" y="1866.0" curvePoint="false"/>
 <arcpath id="008" x="11460.0" y="1922.0" curvePoint="false"/>
 <arcpath id="009" x="11460.0" y="1976.0" curvePoint="false"/>
 <arcpath id="010" x="11434.333333333334" y="2032.0" curvePoint="false"/>
 <arcpath id="011" x="11431.333333333334" y="2055.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CloseTheShotAngle to GKClose2Ball" source="LeaveGoal.stop.CloseTheShotAngle" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11668.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="11665.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="2937.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="2937.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.begin to LeaveGoal.when.GKClose2Ball" source="LeaveGoal.begin" target="LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12088.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="12082.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="11568.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="11568.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to LeaveGoal.when.GKClose2Ball" source="GKClose2Ball" target="LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2937.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2943.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="11922.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="11922.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="11634.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="11634.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="11676.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="11676.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="11596.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="11596.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="11571.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="11568.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball to LeaveGoal.when.GKClose2Ball.held" source="LeaveGoal.when.GKClose2Ball" target="LeaveGoal.when.GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11568.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="11565.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="11322.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="11322.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball to GKClose2Ball" source="LeaveGoal.when.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11568.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="11571.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="11596.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="11596.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="11676.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="11676.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="11634.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="11634.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="11922.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="11922.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="2943.0" y="1592.0" curvePoint="false"/>
 <arcpath id="011" x="2937.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball.held to LeaveGoal.KickOrCatch.T1" source="LeaveGoal.when.GKClose2Ball.held" target="LeaveGoal.KickOrCatch.T1"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11322.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="11325.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="11468.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="11468.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T1 to LeaveGoal.KickOrCatch.T1.taken" source="LeaveGoal.KickOrCatch.T1" target="LeaveGoal.KickOrCatch.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11468.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="11468.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="11306.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="11306.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T1.taken to LeaveGoal.start.KickBall" source="LeaveGoal.KickOrCatch.T1.taken" target="LeaveGoal.start.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11306.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="11306.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="11271.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="11271.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.KickBall to action.KickBall" source="LeaveGoal.start.KickBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11271.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="11268.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="11205.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="11205.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="11715.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="11715.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.KickBall to LeaveGoal.KickBall.running" source="LeaveGoal.start.KickBall" target="LeaveGoal.KickBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11271.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="11274.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="11215.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="11215.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="11888.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="11888.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="action.KickBall to LeaveGoal.stop.KickBall" source="action.KickBall" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11715.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="11718.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="11608.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="11608.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickBall.running to LeaveGoal.stop.KickBall" source="LeaveGoal.KickBall.running" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11888.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="11888.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="11614.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="11608.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.stop.KickBall" source="NOT_GKClose2Ball" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3069.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3060.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3060.0" y="1658.0" curvePoint="false"/>
 <arcpath id="003" x="2230.0" y="1658.0" curvePoint="false"/>
 <arcpath id="004" x="2230.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="2230.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="11602.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="11608.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.KickBall to LeaveGoal.loop" source="LeaveGoal.stop.KickBall" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11608.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="11608.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="11414.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="11414.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="11428.333333333334" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="11431.333333333334" y="2055.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.KickBall to NOT_GKClose2Ball" source="LeaveGoal.stop.KickBall" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11608.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="11602.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="2230.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="2230.0" y="1702.0" curvePoint="false"/>
 <arcpath id="004" x="2230.0" y="1658.0" curvePoint="false"/>
 <arcpath id="005" x="3060.0" y="1658.0" curvePoint="false"/>
 <arcpath id="006" x="3060.0" y="1646.0" curvePoint="false"/>
 <arcpath id="007" x="3069.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball.held to LeaveGoal.KickOrCatch.T2" source="LeaveGoal.when.GKClose2Ball.held" target="LeaveGoal.KickOrCatch.T2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11322.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="11319.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="10848.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="10848.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T2 to LeaveGoal.KickOrCatch.T2.taken" source="LeaveGoal.KickOrCatch.T2" target="LeaveGoal.KickOrCatch.T2.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10848.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="10848.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="11048.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="11048.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T2.taken to LeaveGoal.start.CatchBall" source="LeaveGoal.KickOrCatch.T2.taken" target="LeaveGoal.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11048.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="11048.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="11048.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="11048.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CatchBall to action.CatchBall" source="LeaveGoal.start.CatchBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11048.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="11045.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="11406.666666666666" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="11406.666666666666" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="11311.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="11308.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CatchBall to LeaveGoal.CatchBall.running" source="LeaveGoal.start.CatchBall" target="LeaveGoal.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11048.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="11051.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="11474.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="11474.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="11468.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="11468.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to LeaveGoal.stop.CatchBall" source="action.CatchBall" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11308.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="11308.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="11190.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="11193.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CatchBall.running to LeaveGoal.stop.CatchBall" source="LeaveGoal.CatchBall.running" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11468.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="11465.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="11196.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="11193.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to LeaveGoal.stop.CatchBall" source="GKHasBall" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1343.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1355.0" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="11190.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="11193.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall to LeaveGoal.loop" source="LeaveGoal.stop.CatchBall" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11193.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="11196.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="11486.666666666666" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="11486.666666666666" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="11440.333333333334" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="11431.333333333334" y="2055.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall to GKHasBall" source="LeaveGoal.stop.CatchBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11193.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="11190.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="1355.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="1343.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to LeaveGoal.stop.CatchBall_2" source="action.CatchBall" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11308.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="11314.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="11827.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="11827.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CatchBall.running to LeaveGoal.stop.CatchBall_2" source="LeaveGoal.CatchBall.running" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11468.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="11471.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="11833.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="11827.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.stop.CatchBall_2" source="NOT_GKClose2Ball" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3069.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3066.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3066.0" y="1662.0" curvePoint="false"/>
 <arcpath id="003" x="2240.0" y="1662.0" curvePoint="false"/>
 <arcpath id="004" x="2240.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="2240.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="11821.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="11827.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall_2 to LeaveGoal.loop" source="LeaveGoal.stop.CatchBall_2" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11827.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="11827.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="11285.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="11285.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="11422.333333333334" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="11431.333333333334" y="2055.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall_2 to NOT_GKClose2Ball" source="LeaveGoal.stop.CatchBall_2" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11827.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="11821.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="2240.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="2240.0" y="1702.0" curvePoint="false"/>
 <arcpath id="004" x="2240.0" y="1662.0" curvePoint="false"/>
 <arcpath id="005" x="3066.0" y="1662.0" curvePoint="false"/>
 <arcpath id="006" x="3066.0" y="1646.0" curvePoint="false"/>
 <arcpath id="007" x="3069.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop to LeaveGoal.loop.exit" source="LeaveGoal.loop" target="LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11431.333333333334" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="11428.333333333334" y="2086.0" curvePoint="false"/>
 <arcpath id="002" x="11271.0" y="2142.0" curvePoint="false"/>
 <arcpath id="003" x="11268.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to LeaveGoal.loop.exit" source="GKHasBall" target="LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1343.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1340.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="1065.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="1065.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="11265.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="11268.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.exit to LeaveGoal.end" source="LeaveGoal.loop.exit" target="LeaveGoal.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11268.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="11268.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="11268.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="11268.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.exit to GKHasBall" source="LeaveGoal.loop.exit" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11268.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="11265.0" y="2142.0" curvePoint="false"/>
 <arcpath id="002" x="1065.0" y="2086.0" curvePoint="false"/>
 <arcpath id="003" x="1065.0" y="2032.0" curvePoint="false"/>
 <arcpath id="004" x="1340.0" y="1976.0" curvePoint="false"/>
 <arcpath id="005" x="1343.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop to LeaveGoal.loop.again" source="LeaveGoal.loop" target="LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11431.333333333334" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="11434.333333333334" y="2086.0" curvePoint="false"/>
 <arcpath id="002" x="12328.0" y="2142.0" curvePoint="false"/>
 <arcpath id="003" x="12328.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to LeaveGoal.loop.again" source="NOT_GKHasBall" target="LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1454.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1457.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="2625.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="2625.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="12322.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="12328.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.again to LeaveGoal.begin" source="LeaveGoal.loop.again" target="LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12328.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="12334.0" y="2142.0" curvePoint="false"/>
 <arcpath id="002" x="13520.0" y="2086.0" curvePoint="false"/>
 <arcpath id="003" x="13520.0" y="2032.0" curvePoint="false"/>
 <arcpath id="004" x="13520.0" y="1976.0" curvePoint="false"/>
 <arcpath id="005" x="13520.0" y="1922.0" curvePoint="false"/>
 <arcpath id="006" x="13520.0" y="1866.0" curvePoint="false"/>
 <arcpath id="007" x="13520.0" y="1812.0" curvePoint="false"/>
 <arcpath id="008" x="13520.0" y="1756.0" curvePoint="false"/>
 <arcpath id="009" x="13520.0" y="1702.0" curvePoint="false"/>
 <arcpath id="010" x="13520.0" y="1646.0" curvePoint="false"/>
 <arcpath id="011" x="13520.0" y="1592.0" curvePoint="false"/>
 <arcpath id="012" x="13520.0" y="1536.0" curvePoint="false"/>
 <arcpath id="013" x="13520.0" y="1482.0" curvePoint="false"/>
 <arcpath id="014" x="13520.0" y="1426.0" curvePoint="false"/>
 <arcpath id="015" x="13520.0" y="1372.0" curvePoint="false"/>
 <arcpath id="016" x="13520.0" y="1316.0" curvePoint="false"/>
 <arcpath id="017" x="13520.0" y="1262.0" curvePoint="false"/>
 <arcpath id="018" x="13520.0" y="1206.0" curvePoint="false"/>
 <arcpath id="019" x="13520.0" y="1152.0" curvePoint="false"/>
 <arcpath id="020" x="13520.0" y="1096.0" curvePoint="false"/>
 <arcpath id="021" x="13520.0" y="1042.0" curvePoint="false"/>
 <arcpath id="022" x="12094.0" y="986.0" curvePoint="false"/>
 <arcpath id="023" x="12088.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.again to NOT_GKHasBall" source="LeaveGoal.loop.again" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12328.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="12322.0" y="2142.0" curvePoint="false"/>
 <arcpath id="002" x="2625.0" y="2086.0" curvePoint="false"/>
 <arcpath id="003" x="2625.0" y="2032.0" curvePoint="false"/>
 <arcpath id="004" x="1457.0" y="1976.0" curvePoint="false"/>
 <arcpath id="005" x="1454.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.end to LeaveGoal.finish" source="LeaveGoal.end" target="LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11268.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="11268.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="11285.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="11288.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="task.LeaveGoal to LeaveGoal.finish" source="task.LeaveGoal" target="LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10088.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="10088.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="10120.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="10120.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="10170.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="10170.0" y="1206.0" curvePoint="false"/>
 <arcpath id="006" x="10220.0" y="1262.0" curvePoint="false"/>
 <arcpath id="007" x="10220.0" y="1316.0" curvePoint="false"/>
 <arcpath id="008" x="10599.0" y="1372.0" curvePoint="false"/>
 <arcpath id="009" x="10599.0" y="1426.0" curvePoint="false"/>
 <arcpath id="010" x="10598.0" y="1482.0" curvePoint="false"/>
 <arcpath id="011" x="10598.0" y="1536.0" curvePoint="false"/>
 <arcpath id="012" x="10370.0" y="1592.0" curvePoint="false"/>
 <arcpath id="013" x="10370.0" y="1646.0" curvePoint="false"/>
 <arcpath id="014" x="10850.0" y="1702.0" curvePoint="false"/>
 <arcpath id="015" x="10850.0" y="1756.0" curvePoint="false"/>
 <arcpath id="016" x="10850.0" y="1812.0" curvePoint="false"/>
 <arcpath id="017" x="10850.0" y="1866.0" curvePoint="false"/>
 <arcpath id="018" x="11130.0" y="1922.0" curvePoint="false"/>
 <arcpath id="019" x="11130.0" y="1976.0" curvePoint="false"/>
 <arcpath id="020" x="11130.0" y="2032.0" curvePoint="false"/>
 <arcpath id="021" x="11130.0" y="2086.0" curvePoint="false"/>
 <arcpath id="022" x="11431.0" y="2142.0" curvePoint="false"/>
 <arcpath id="023" x="11431.0" y="2196.0" curvePoint="false"/>
 <arcpath id="024" x="11389.0" y="2252.0" curvePoint="false"/>
 <arcpath id="025" x="11389.0" y="2306.0" curvePoint="false"/>
 <arcpath id="026" x="11291.0" y="2362.0" curvePoint="false"/>
 <arcpath id="027" x="11288.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.finish to BallInterception.loop" source="LeaveGoal.finish" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11288.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="11288.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="11325.6" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="11328.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.T1" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.T1"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11648.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="11648.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="11248.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="11248.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T1 to BallInterception.LeaveOrStay.T1.taken" source="BallInterception.LeaveOrStay.T1" target="BallInterception.LeaveOrStay.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11248.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="11248.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="11269.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="11269.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T1.taken to BallInterception.start.DefendOnGoalLine" source="BallInterception.LeaveOrStay.T1.taken" target="BallInterception.start.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11269.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="11269.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="11262.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="11262.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11262.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="11265.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="11776.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="11776.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="11520.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="11520.0" y="1096.0" curvePoint="false"/>
 <arcpath id="006" x="11586.0" y="1152.0" curvePoint="false"/>
 <arcpath id="007" x="11586.0" y="1206.0" curvePoint="false"/>
 <arcpath id="008" x="11391.0" y="1262.0" curvePoint="false"/>
 <arcpath id="009" x="11391.0" y="1316.0" curvePoint="false"/>
 <arcpath id="010" x="12320.0" y="1372.0" curvePoint="false"/>
 <arcpath id="011" x="12320.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine to BallInterception.DefendOnGoalLine.running" source="BallInterception.start.DefendOnGoalLine" target="BallInterception.DefendOnGoalLine.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11262.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="11259.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="11459.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="11459.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12320.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="12332.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="12281.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="12278.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running to BallInterception.stop.DefendOnGoalLine" source="BallInterception.DefendOnGoalLine.running" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11459.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="11459.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="11203.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="11203.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="11294.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="11294.0" y="1206.0" curvePoint="false"/>
 <arcpath id="006" x="10615.0" y="1262.0" curvePoint="false"/>
 <arcpath id="007" x="10615.0" y="1316.0" curvePoint="false"/>
 <arcpath id="008" x="10609.0" y="1372.0" curvePoint="false"/>
 <arcpath id="009" x="10609.0" y="1426.0" curvePoint="false"/>
 <arcpath id="010" x="12275.0" y="1482.0" curvePoint="false"/>
 <arcpath id="011" x="12278.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallInterception.stop.DefendOnGoalLine" source="NOT_BallInPenaltyArea" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3426.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3435.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="12275.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="12278.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12278.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="12281.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="11743.333333333334" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="11743.333333333334" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="11860.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="11860.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="11799.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="11799.0" y="1866.0" curvePoint="false"/>
 <arcpath id="008" x="11543.333333333334" y="1922.0" curvePoint="false"/>
 <arcpath id="009" x="11543.333333333334" y="1976.0" curvePoint="false"/>
 <arcpath id="010" x="11559.333333333334" y="2032.0" curvePoint="false"/>
 <arcpath id="011" x="11559.333333333334" y="2086.0" curvePoint="false"/>
 <arcpath id="012" x="11451.0" y="2142.0" curvePoint="false"/>
 <arcpath id="013" x="11451.0" y="2196.0" curvePoint="false"/>
 <arcpath id="014" x="11410.0" y="2252.0" curvePoint="false"/>
 <arcpath id="015" x="11410.0" y="2306.0" curvePoint="false"/>
 <arcpath id="016" x="11440.0" y="2362.0" curvePoint="false"/>
 <arcpath id="017" x="11440.0" y="2416.0" curvePoint="false"/>
 <arcpath id="018" x="11335.2" y="2472.0" curvePoint="false"/>
 <arcpath id="019" x="11328.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine to NOT_BallInPenaltyArea" source="BallInterception.stop.DefendOnGoalLine" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12278.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="12275.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="3435.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="3426.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.Back" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.Back"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11648.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="11642.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="10948.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="10948.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.Back to BallInterception.LeaveOrStay.Back.taken" source="BallInterception.LeaveOrStay.Back" target="BallInterception.LeaveOrStay.Back.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10948.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="10948.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="10948.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="10948.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.Back.taken to BallInterception.start.Go2HomePosition" source="BallInterception.LeaveOrStay.Back.taken" target="BallInterception.start.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10948.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="10948.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="10948.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="10948.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition to action.Go2HomePosition" source="BallInterception.start.Go2HomePosition" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10948.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="10945.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="10611.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="10608.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition to BallInterception.Go2HomePosition.running" source="BallInterception.start.Go2HomePosition" target="BallInterception.Go2HomePosition.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10948.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="10951.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="11131.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="11131.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to BallInterception.stop.Go2HomePosition" source="action.Go2HomePosition" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10608.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="10614.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="11228.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="11231.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.Go2HomePosition.running to BallInterception.stop.Go2HomePosition" source="BallInterception.Go2HomePosition.running" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11131.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="11131.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="11234.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="11231.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to BallInterception.stop.Go2HomePosition" source="GKInPosition" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1203.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1215.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="10996.666666666666" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="10996.666666666666" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="11020.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="11020.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="11381.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="11381.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="11576.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="11576.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="11228.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="11231.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition to BallInterception.after.Go2HomePosition" source="BallInterception.stop.Go2HomePosition" target="BallInterception.after.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11231.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="11234.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="11668.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="11668.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition to GKInPosition" source="BallInterception.stop.Go2HomePosition" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11231.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="11228.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="11576.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="11576.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="11381.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="11381.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="11020.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="11020.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="10996.666666666666" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="10996.666666666666" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="1215.0" y="1592.0" curvePoint="false"/>
 <arcpath id="011" x="1203.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.Go2HomePosition to BallInterception.start.DefendOnGoalLine_2" source="BallInterception.after.Go2HomePosition" target="BallInterception.start.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11668.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="11668.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="11704.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="11704.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_2 to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine_2" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11704.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="11707.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="12326.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="12320.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_2 to BallInterception.DefendOnGoalLine.running_2" source="BallInterception.start.DefendOnGoalLine_2" target="BallInterception.DefendOnGoalLine.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11704.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="11701.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="11961.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="11961.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine_2" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12320.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="12328.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="11953.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="11950.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running_2 to BallInterception.stop.DefendOnGoalLine_2" source="BallInterception.DefendOnGoalLine.running_2" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11961.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="11961.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="11947.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="11950.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallInterception.stop.DefendOnGoalLine_2" source="NOT_BallInPenaltyArea" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3426.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3429.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="11947.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="11950.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_2 to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine_2" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11950.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="11953.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="11696.666666666666" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="11696.666666666666" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="11850.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="11850.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="11550.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="11550.0" y="1866.0" curvePoint="false"/>
 <arcpath id="008" x="11476.666666666666" y="1922.0" curvePoint="false"/>
 <arcpath id="009" x="11476.666666666666" y="1976.0" curvePoint="false"/>
 <arcpath id="010" x="11403.333333333334" y="2032.0" curvePoint="false"/>
 <arcpath id="011" x="11403.333333333334" y="2086.0" curvePoint="false"/>
 <arcpath id="012" x="11441.0" y="2142.0" curvePoint="false"/>
 <arcpath id="013" x="11441.0" y="2196.0" curvePoint="false"/>
 <arcpath id="014" x="11399.0" y="2252.0" curvePoint="false"/>
 <arcpath id="015" x="11399.0" y="2306.0" curvePoint="false"/>
 <arcpath id="016" x="11430.0" y="2362.0" curvePoint="false"/>
 <arcpath id="017" x="11430.0" y="2416.0" curvePoint="false"/>
 <arcpath id="018" x="11330.4" y="2472.0" curvePoint="false"/>
 <arcpath id="019" x="11328.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_2 to NOT_BallInPenaltyArea" source="BallInterception.stop.DefendOnGoalLine_2" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11950.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="11947.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="3429.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="3426.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.begin to BallInterception.when.BallInCloseGoal" source="BallInterception.begin" target="BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12008.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="12011.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="12004.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="12004.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="12189.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="12189.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallInterception.when.BallInCloseGoal" source="BallInCloseGoal" target="BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4083.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="4083.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="12186.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="12189.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal to BallInterception.when.BallInCloseGoal.held" source="BallInterception.when.BallInCloseGoal" target="BallInterception.when.BallInCloseGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12189.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="12192.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="12010.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="12010.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="12004.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="12004.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal to BallInCloseGoal" source="BallInterception.when.BallInCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12189.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="12186.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="4083.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="4083.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal.held to BallInterception.start.GoTowardsTheBall" source="BallInterception.when.BallInCloseGoal.held" target="BallInterception.start.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12004.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="12004.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="11973.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="11973.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.GoTowardsTheBall to action.GoTowardsTheBall" source="BallInterception.start.GoTowardsTheBall" target="action.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11973.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="11976.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="12350.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="12350.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.GoTowardsTheBall to BallInterception.GoTowardsTheBall.running" source="BallInterception.start.GoTowardsTheBall" target="BallInterception.GoTowardsTheBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11973.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="11970.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="12015.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="12015.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="action.GoTowardsTheBall to BallInterception.stop.GoTowardsTheBall" source="action.GoTowardsTheBall" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12350.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="12353.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="11976.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="11973.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.GoTowardsTheBall.running to BallInterception.stop.GoTowardsTheBall" source="BallInterception.GoTowardsTheBall.running" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12015.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="12015.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="11970.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="11973.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to BallInterception.stop.GoTowardsTheBall" source="GKClose2Ball" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2937.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2949.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="12730.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="12730.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="12727.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="12727.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="12423.333333333332" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="12423.333333333332" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="12274.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="12274.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="12215.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="12215.0" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="11963.333333333334" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="11963.333333333334" y="932.0" curvePoint="false"/>
 <arcpath id="014" x="11976.0" y="876.0" curvePoint="false"/>
 <arcpath id="015" x="11973.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.GoTowardsTheBall to BallInterception.after.GoTowardsTheBall" source="BallInterception.stop.GoTowardsTheBall" target="BallInterception.after.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11973.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="11970.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="10810.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="10810.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.GoTowardsTheBall to GKClose2Ball" source="BallInterception.stop.GoTowardsTheBall" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11973.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="11976.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="11963.333333333334" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="11963.333333333334" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="12215.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="12215.0" y="1096.0" curvePoint="false"/>
 <arcpath id="006" x="12274.0" y="1152.0" curvePoint="false"/>
 <arcpath id="007" x="12274.0" y="1206.0" curvePoint="false"/>
 <arcpath id="008" x="12423.333333333332" y="1262.0" curvePoint="false"/>
 <arcpath id="009" x="12423.333333333332" y="1316.0" curvePoint="false"/>
 <arcpath id="010" x="12727.0" y="1372.0" curvePoint="false"/>
 <arcpath id="011" x="12727.0" y="1426.0" curvePoint="false"/>
 <arcpath id="012" x="12730.0" y="1482.0" curvePoint="false"/>
 <arcpath id="013" x="12730.0" y="1536.0" curvePoint="false"/>
 <arcpath id="014" x="2949.0" y="1592.0" curvePoint="false"/>
 <arcpath id="015" x="2937.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.GoTowardsTheBall to BallInterception.start.CatchBall" source="BallInterception.after.GoTowardsTheBall" target="BallInterception.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10810.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="10810.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="10949.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="10949.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.CatchBall to action.CatchBall" source="BallInterception.start.CatchBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10949.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="10952.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="11284.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="11284.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="10805.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="10805.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="10872.5" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="10872.5" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="10940.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="10940.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="11007.5" y="1592.0" curvePoint="false"/>
 <arcpath id="011" x="11007.5" y="1646.0" curvePoint="false"/>
 <arcpath id="012" x="11305.0" y="1702.0" curvePoint="false"/>
 <arcpath id="013" x="11308.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.CatchBall to BallInterception.CatchBall.running" source="BallInterception.start.CatchBall" target="BallInterception.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10949.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="10946.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="10688.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="10688.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to BallInterception.stop.CatchBall" source="action.CatchBall" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11308.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="11302.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="10925.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="10928.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.CatchBall.running to BallInterception.stop.CatchBall" source="BallInterception.CatchBall.running" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10688.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="10691.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="11666.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="11666.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="12292.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="12292.0" y="1426.0" curvePoint="false"/>
 <arcpath id="006" x="12574.0" y="1482.0" curvePoint="false"/>
 <arcpath id="007" x="12574.0" y="1536.0" curvePoint="false"/>
 <arcpath id="008" x="11753.333333333334" y="1592.0" curvePoint="false"/>
 <arcpath id="009" x="11753.333333333334" y="1646.0" curvePoint="false"/>
 <arcpath id="010" x="12100.0" y="1702.0" curvePoint="false"/>
 <arcpath id="011" x="12100.0" y="1756.0" curvePoint="false"/>
 <arcpath id="012" x="10931.0" y="1812.0" curvePoint="false"/>
 <arcpath id="013" x="10928.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to BallInterception.stop.CatchBall" source="GKHasBall" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1343.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1349.0" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="10925.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="10928.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall to BallInterception.loop" source="BallInterception.stop.CatchBall" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10928.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="10931.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="11590.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="11590.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="11590.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="11590.0" y="2086.0" curvePoint="false"/>
 <arcpath id="006" x="11461.0" y="2142.0" curvePoint="false"/>
 <arcpath id="007" x="11461.0" y="2196.0" curvePoint="false"/>
 <arcpath id="008" x="11450.0" y="2252.0" curvePoint="false"/>
 <arcpath id="009" x="11450.0" y="2306.0" curvePoint="false"/>
 <arcpath id="010" x="11450.0" y="2362.0" curvePoint="false"/>
 <arcpath id="011" x="11450.0" y="2416.0" curvePoint="false"/>
 <arcpath id="012" x="11340.0" y="2472.0" curvePoint="false"/>
 <arcpath id="013" x="11328.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall to GKHasBall" source="BallInterception.stop.CatchBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10928.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="10925.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="1349.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="1343.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to BallInterception.stop.CatchBall_2" source="action.CatchBall" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11308.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="11320.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="12068.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="12068.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.CatchBall.running to BallInterception.stop.CatchBall_2" source="BallInterception.CatchBall.running" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10688.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="10685.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="11401.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="11401.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="11620.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="11620.0" y="1426.0" curvePoint="false"/>
 <arcpath id="006" x="12584.0" y="1482.0" curvePoint="false"/>
 <arcpath id="007" x="12584.0" y="1536.0" curvePoint="false"/>
 <arcpath id="008" x="12205.0" y="1592.0" curvePoint="false"/>
 <arcpath id="009" x="12205.0" y="1646.0" curvePoint="false"/>
 <arcpath id="010" x="12497.5" y="1702.0" curvePoint="false"/>
 <arcpath id="011" x="12497.5" y="1756.0" curvePoint="false"/>
 <arcpath id="012" x="12074.0" y="1812.0" curvePoint="false"/>
 <arcpath id="013" x="12068.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to BallInterception.stop.CatchBall_2" source="NOT_GKClose2Ball" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3069.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3072.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3072.0" y="1666.0" curvePoint="false"/>
 <arcpath id="003" x="2250.0" y="1666.0" curvePoint="false"/>
 <arcpath id="004" x="2250.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="2250.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="12062.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="12068.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall_2 to BallInterception.loop" source="BallInterception.stop.CatchBall_2" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12068.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="12068.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="10910.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="10910.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="10990.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="10990.0" y="2086.0" curvePoint="false"/>
 <arcpath id="006" x="11070.0" y="2142.0" curvePoint="false"/>
 <arcpath id="007" x="11070.0" y="2196.0" curvePoint="false"/>
 <arcpath id="008" x="11150.0" y="2252.0" curvePoint="false"/>
 <arcpath id="009" x="11150.0" y="2306.0" curvePoint="false"/>
 <arcpath id="010" x="11230.0" y="2362.0" curvePoint="false"/>
 <arcpath id="011" x="11230.0" y="2416.0" curvePoint="false"/>
 <arcpath id="012" x="11320.8" y="2472.0" curvePoint="false"/>
 <arcpath id="013" x="11328.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall_2 to NOT_GKClose2Ball" source="BallInterception.stop.CatchBall_2" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12068.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="12062.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="2250.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="2250.0" y="1702.0" curvePoint="false"/>
 <arcpath id="004" x="2250.0" y="1666.0" curvePoint="false"/>
 <arcpath id="005" x="3072.0" y="1666.0" curvePoint="false"/>
 <arcpath id="006" x="3072.0" y="1646.0" curvePoint="false"/>
 <arcpath id="007" x="3069.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.begin to BallInterception.when.BallInOffGoal" source="BallInterception.begin" target="BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12008.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="12005.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="11994.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="11994.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="12496.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="12496.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInOffGoal to BallInterception.when.BallInOffGoal" source="BallInOffGoal" target="BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4437.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="4437.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="12493.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="12496.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal to BallInterception.when.BallInOffGoal.held" source="BallInterception.when.BallInOffGoal" target="BallInterception.when.BallInOffGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12496.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="12499.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="11926.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="11926.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="10468.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="10468.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal to BallInOffGoal" source="BallInterception.when.BallInOffGoal" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12496.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="12493.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="4437.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="4437.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal.held to BallInterception.start.Go2HomePosition_2" source="BallInterception.when.BallInOffGoal.held" target="BallInterception.start.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10468.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="10468.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="10468.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="10468.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition_2 to action.Go2HomePosition" source="BallInterception.start.Go2HomePosition_2" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10468.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="10471.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="10492.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="10492.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="10495.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="10495.0" y="876.0" curvePoint="false"/>
 <arcpath id="006" x="10605.0" y="932.0" curvePoint="false"/>
 <arcpath id="007" x="10608.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition_2 to BallInterception.Go2HomePosition.running_2" source="BallInterception.start.Go2HomePosition_2" target="BallInterception.Go2HomePosition.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10468.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="10465.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="10168.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="10168.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to BallInterception.stop.Go2HomePosition_2" source="action.Go2HomePosition" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10608.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="10608.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="10625.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="10628.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.Go2HomePosition.running_2 to BallInterception.stop.Go2HomePosition_2" source="BallInterception.Go2HomePosition.running_2" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10168.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="10168.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="13076.666666666668" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="13076.666666666668" y="876.0" curvePoint="false"/>
 <arcpath id="004" x="11843.333333333334" y="932.0" curvePoint="false"/>
 <arcpath id="005" x="11843.333333333334" y="986.0" curvePoint="false"/>
 <arcpath id="006" x="10631.0" y="1042.0" curvePoint="false"/>
 <arcpath id="007" x="10628.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to BallInterception.stop.Go2HomePosition_2" source="GKInPosition" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1203.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1211.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="10608.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="10608.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="10619.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="10619.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="10496.666666666666" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="10496.666666666666" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="10553.333333333334" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="10553.333333333334" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="10625.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="10628.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition_2 to BallInterception.after.Go2HomePosition_2" source="BallInterception.stop.Go2HomePosition_2" target="BallInterception.after.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10628.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="10631.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="10974.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="10974.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition_2 to GKInPosition" source="BallInterception.stop.Go2HomePosition_2" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10628.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="10625.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="10553.333333333334" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="10553.333333333334" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="10496.666666666666" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="10496.666666666666" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="10619.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="10619.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="10608.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="10608.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="1211.0" y="1592.0" curvePoint="false"/>
 <arcpath id="011" x="1203.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.Go2HomePosition_2 to BallInterception.start.DefendOnGoalLine_3" source="BallInterception.after.Go2HomePosition_2" target="BallInterception.start.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10974.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="10974.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="11064.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="11064.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_3 to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine_3" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11064.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="11067.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="12314.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="12320.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_3 to BallInterception.DefendOnGoalLine.running_3" source="BallInterception.start.DefendOnGoalLine_3" target="BallInterception.DefendOnGoalLine.running_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11064.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="11061.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="10268.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="10268.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine_3" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12320.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="12324.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="10294.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="10288.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running_3 to BallInterception.stop.DefendOnGoalLine_3" source="BallInterception.DefendOnGoalLine.running_3" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10268.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="10268.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="10288.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="10288.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to BallInterception.stop.DefendOnGoalLine_3" source="NOT_BallInOffGoal" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4576.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="4570.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="2065.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="2065.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="1665.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="1665.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="1265.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="1265.0" y="766.0" curvePoint="false"/>
 <arcpath id="008" x="865.0" y="822.0" curvePoint="false"/>
 <arcpath id="009" x="865.0" y="876.0" curvePoint="false"/>
 <arcpath id="010" x="465.0" y="932.0" curvePoint="false"/>
 <arcpath id="011" x="465.0" y="986.0" curvePoint="false"/>
 <arcpath id="012" x="65.0" y="1042.0" curvePoint="false"/>
 <arcpath id="013" x="65.0" y="1096.0" curvePoint="false"/>
 <arcpath id="014" x="65.0" y="1152.0" curvePoint="false"/>
 <arcpath id="015" x="65.0" y="1206.0" curvePoint="false"/>
 <arcpath id="016" x="65.0" y="1262.0" curvePoint="false"/>
 <arcpath id="017" x="65.0" y="1316.0" curvePoint="false"/>
 <arcpath id="018" x="525.0" y="1372.0" curvePoint="false"/>
 <arcpath id="019" x="525.0" y="1426.0" curvePoint="false"/>
 <arcpath id="020" x="10282.0" y="1482.0" curvePoint="false"/>
 <arcpath id="021" x="10288.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_3 to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine_3" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10288.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="10288.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="10270.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="10270.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="10270.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="10270.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="10270.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="10270.0" y="1866.0" curvePoint="false"/>
 <arcpath id="008" x="10270.0" y="1922.0" curvePoint="false"/>
 <arcpath id="009" x="10270.0" y="1976.0" curvePoint="false"/>
 <arcpath id="010" x="10270.0" y="2032.0" curvePoint="false"/>
 <arcpath id="011" x="10270.0" y="2086.0" curvePoint="false"/>
 <arcpath id="012" x="10270.0" y="2142.0" curvePoint="false"/>
 <arcpath id="013" x="10270.0" y="2196.0" curvePoint="false"/>
 <arcpath id="014" x="10270.0" y="2252.0" curvePoint="false"/>
 <arcpath id="015" x="10270.0" y="2306.0" curvePoint="false"/>
 <arcpath id="016" x="10270.0" y="2362.0" curvePoint="false"/>
 <arcpath id="017" x="10270.0" y="2416.0" curvePoint="false"/>
 <arcpath id="018" x="11316.0" y="2472.0" curvePoint="false"/>
 <arcpath id="019" x="11328.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_3 to NOT_BallInOffGoal" source="BallInterception.stop.DefendOnGoalLine_3" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10288.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="10282.0" y="1482.0" curvePoint="false"/>
 <arcpath id="002" x="525.0" y="1426.0" curvePoint="false"/>
 <arcpath id="003" x="525.0" y="1372.0" curvePoint="false"/>
 <arcpath id="004" x="65.0" y="1316.0" curvePoint="false"/>
 <arcpath id="005" x="65.0" y="1262.0" curvePoint="false"/>
 <arcpath id="006" x="65.0" y="1206.0" curvePoint="false"/>
 <arcpath id="007" x="65.0" y="1152.0" curvePoint="false"/>
 <arcpath id="008" x="65.0" y="1096.0" curvePoint="false"/>
 <arcpath id="009" x="65.0" y="1042.0" curvePoint="false"/>
 <arcpath id="010" x="465.0" y="986.0" curvePoint="false"/>
 <arcpath id="011" x="465.0" y="932.0" curvePoint="false"/>
 <arcpath id="012" x="865.0" y="876.0" curvePoint="false"/>
 <arcpath id="013" x="865.0" y="822.0" curvePoint="false"/>
 <arcpath id="014" x="1265.0" y="766.0" curvePoint="false"/>
 <arcpath id="015" x="1265.0" y="712.0" curvePoint="false"/>
 <arcpath id="016" x="1665.0" y="656.0" curvePoint="false"/>
 <arcpath id="017" x="1665.0" y="602.0" curvePoint="false"/>
 <arcpath id="018" x="2065.0" y="546.0" curvePoint="false"/>
 <arcpath id="019" x="2065.0" y="492.0" curvePoint="false"/>
 <arcpath id="020" x="4570.0" y="436.0" curvePoint="false"/>
 <arcpath id="021" x="4576.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop to BallInterception.loop.exit" source="BallInterception.loop" target="BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11328.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="11325.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="11311.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="11308.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to BallInterception.loop.exit" source="GKHasBall" target="BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1343.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1346.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="2725.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="2725.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="2305.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="2305.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="2305.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="2305.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="2305.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="2305.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="1915.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="1915.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="11305.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="11308.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.exit to BallInterception.end" source="BallInterception.loop.exit" target="BallInterception.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11308.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="11308.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="11308.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="11308.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.exit to GKHasBall" source="BallInterception.loop.exit" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11308.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="11305.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="1915.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="1915.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="2305.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="2305.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="2305.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="2305.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="2305.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="2305.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="2725.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="2725.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="1346.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="1343.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop to BallInterception.loop.again" source="BallInterception.loop" target="BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11328.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="11331.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="11908.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="11908.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallInterception.loop.again" source="NOT_GKHasBall" target="BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1454.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1451.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="1590.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="1590.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="1697.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="1697.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="1804.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="1804.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="1911.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="1911.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="2018.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="2018.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="11902.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="11908.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.again to BallInterception.begin" source="BallInterception.loop.again" target="BallInterception.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11908.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="11914.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="13530.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="13530.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="13530.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="13530.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="13530.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="13530.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="13530.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="13530.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="13530.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="13530.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="13530.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="13530.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="13530.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="13530.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="13530.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="13530.0" y="1702.0" curvePoint="false"/>
 <arcpath id="018" x="13530.0" y="1646.0" curvePoint="false"/>
 <arcpath id="019" x="13530.0" y="1592.0" curvePoint="false"/>
 <arcpath id="020" x="13530.0" y="1536.0" curvePoint="false"/>
 <arcpath id="021" x="13530.0" y="1482.0" curvePoint="false"/>
 <arcpath id="022" x="13530.0" y="1426.0" curvePoint="false"/>
 <arcpath id="023" x="13530.0" y="1372.0" curvePoint="false"/>
 <arcpath id="024" x="13530.0" y="1316.0" curvePoint="false"/>
 <arcpath id="025" x="13530.0" y="1262.0" curvePoint="false"/>
 <arcpath id="026" x="13530.0" y="1206.0" curvePoint="false"/>
 <arcpath id="027" x="13530.0" y="1152.0" curvePoint="false"/>
 <arcpath id="028" x="13530.0" y="1096.0" curvePoint="false"/>
 <arcpath id="029" x="13530.0" y="1042.0" curvePoint="false"/>
 <arcpath id="030" x="13530.0" y="986.0" curvePoint="false"/>
 <arcpath id="031" x="13530.0" y="932.0" curvePoint="false"/>
 <arcpath id="032" x="13530.0" y="876.0" curvePoint="false"/>
 <arcpath id="033" x="13530.0" y="822.0" curvePoint="false"/>
 <arcpath id="034" x="13530.0" y="766.0" curvePoint="false"/>
 <arcpath id="035" x="13530.0" y="712.0" curvePoint="false"/>
 <arcpath id="036" x="13530.0" y="656.0" curvePoint="false"/>
 <arcpath id="037" x="13530.0" y="602.0" curvePoint="false"/>
 <arcpath id="038" x="13530.0" y="546.0" curvePoint="false"/>
 <arcpath id="039" x="13530.0" y="492.0" curvePoint="false"/>
 <arcpath id="040" x="13530.0" y="436.0" curvePoint="false"/>
 <arcpath id="041" x="13530.0" y="382.0" curvePoint="false"/>
 <arcpath id="042" x="13530.0" y="326.0" curvePoint="false"/>
 <arcpath id="043" x="13530.0" y="272.0" curvePoint="false"/>
 <arcpath id="044" x="13530.0" y="216.0" curvePoint="false"/>
 <arcpath id="045" x="13530.0" y="162.0" curvePoint="false"/>
 <arcpath id="046" x="12017.0" y="106.0" curvePoint="false"/>
 <arcpath id="047" x="12008.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.again to NOT_GKHasBall" source="BallInterception.loop.again" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11908.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="11902.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="2018.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="2018.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="1911.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="1911.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="1804.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="1804.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="1697.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="1697.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="1590.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="1590.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="1451.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="1454.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.end to BallInterception.finish" source="BallInterception.end" target="BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11308.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="11308.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="9771.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="9768.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="task.BallInterception to BallInterception.finish" source="task.BallInterception" target="BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9768.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="9768.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="9750.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="9750.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="9750.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="9750.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="9750.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="9750.0" y="436.0" curvePoint="false"/>
 <arcpath id="008" x="9750.0" y="492.0" curvePoint="false"/>
 <arcpath id="009" x="9750.0" y="546.0" curvePoint="false"/>
 <arcpath id="010" x="9750.0" y="602.0" curvePoint="false"/>
 <arcpath id="011" x="9750.0" y="656.0" curvePoint="false"/>
 <arcpath id="012" x="9750.0" y="712.0" curvePoint="false"/>
 <arcpath id="013" x="9750.0" y="766.0" curvePoint="false"/>
 <arcpath id="014" x="9750.0" y="822.0" curvePoint="false"/>
 <arcpath id="015" x="9750.0" y="876.0" curvePoint="false"/>
 <arcpath id="016" x="9750.0" y="932.0" curvePoint="false"/>
 <arcpath id="017" x="9750.0" y="986.0" curvePoint="false"/>
 <arcpath id="018" x="9750.0" y="1042.0" curvePoint="false"/>
 <arcpath id="019" x="9750.0" y="1096.0" curvePoint="false"/>
 <arcpath id="020" x="9750.0" y="1152.0" curvePoint="false"/>
 <arcpath id="021" x="9750.0" y="1206.0" curvePoint="false"/>
 <arcpath id="022" x="9750.0" y="1262.0" curvePoint="false"/>
 <arcpath id="023" x="9750.0" y="1316.0" curvePoint="false"/>
 <arcpath id="024" x="9750.0" y="1372.0" curvePoint="false"/>
 <arcpath id="025" x="9750.0" y="1426.0" curvePoint="false"/>
 <arcpath id="026" x="9750.0" y="1482.0" curvePoint="false"/>
 <arcpath id="027" x="9750.0" y="1536.0" curvePoint="false"/>
 <arcpath id="028" x="9750.0" y="1592.0" curvePoint="false"/>
 <arcpath id="029" x="9750.0" y="1646.0" curvePoint="false"/>
 <arcpath id="030" x="9750.0" y="1702.0" curvePoint="false"/>
 <arcpath id="031" x="9750.0" y="1756.0" curvePoint="false"/>
 <arcpath id="032" x="9750.0" y="1812.0" curvePoint="false"/>
 <arcpath id="033" x="9750.0" y="1866.0" curvePoint="false"/>
 <arcpath id="034" x="9750.0" y="1922.0" curvePoint="false"/>
 <arcpath id="035" x="9750.0" y="1976.0" curvePoint="false"/>
 <arcpath id="036" x="9750.0" y="2032.0" curvePoint="false"/>
 <arcpath id="037" x="9750.0" y="2086.0" curvePoint="false"/>
 <arcpath id="038" x="9750.0" y="2142.0" curvePoint="false"/>
 <arcpath id="039" x="9750.0" y="2196.0" curvePoint="false"/>
 <arcpath id="040" x="9750.0" y="2252.0" curvePoint="false"/>
 <arcpath id="041" x="9750.0" y="2306.0" curvePoint="false"/>
 <arcpath id="042" x="9750.0" y="2362.0" curvePoint="false"/>
 <arcpath id="043" x="9750.0" y="2416.0" curvePoint="false"/>
 <arcpath id="044" x="9750.0" y="2472.0" curvePoint="false"/>
 <arcpath id="045" x="9750.0" y="2526.0" curvePoint="false"/>
 <arcpath id="046" x="9750.0" y="2582.0" curvePoint="false"/>
 <arcpath id="047" x="9750.0" y="2636.0" curvePoint="false"/>
 <arcpath id="048" x="9750.0" y="2692.0" curvePoint="false"/>
 <arcpath id="049" x="9750.0" y="2746.0" curvePoint="false"/>
 <arcpath id="050" x="9765.0" y="2802.0" curvePoint="false"/>
 <arcpath id="051" x="9768.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.finish to plan.done" source="BallInterception.finish" target="plan.done"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9768.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="9768.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="9768.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="9768.0" y="2935.0" curvePoint="false"/>
</arc>
</net>
</pnml>
